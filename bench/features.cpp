// Time per step of the feature pipeline (thesis §3.2, Algorithm 4) on pairs of CGAL samples:
// analysis of both models, alignment, pairing, and the feature-constrained map of B.
// usage: bench_features [--no-map] [A B ...]   (pairs of file names in the sample folder)
#include "core/features/feature_correspondence.h"
#include "core/io/load_mesh.h"
#include "core/sphere/sphere_map.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace spheremorph::core;

int main(int argc, char** argv) {
  bool map = true;
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--no-map")) map = false;
    else names.push_back(argv[i]);
  }
  if (names.empty()) names = {"cow.off", "bull.off", "cow.off", "triceratops.off", "camel.off", "elephant.off", "head.off", "mannequin-devil.off"};
  if (names.size() % 2) {
    std::fprintf(stderr, "bench_features: give mesh names in pairs\n");
    return 1;
  }
  const std::string dir = SPHEREMORPH_DATA_DIR;
  std::printf("%-34s %7s %7s | %8s %8s %8s %8s %8s %8s | %8s | %6s %5s | %7s %7s %6s %9s %8s\n", "pair", "FA", "FB", "concav",
              "regions", "graph", "points", "align", "pairing", "total(a)", "pairs", "unm.B", "before", "after", "iters", "flipped", "map(b)");
  for (std::size_t i = 0; i < names.size(); i += 2) {
    const Mesh a = loadMesh(dir + "/" + names[i]).mesh, b = loadMesh(dir + "/" + names[i + 1]).mesh;
    const auto t0 = std::chrono::steady_clock::now();
    FeatureCorrespondenceOptions o;
    const FeatureCorrespondenceResult r = computeFeatureCorrespondence(a, b, o, nullProgress());
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.status != Status::Ok) {
      std::printf("%s / %s: %s\n", names[i].c_str(), names[i + 1].c_str(), r.message.c_str());
      continue;
    }
    const Json& s = r.report.at("seconds");
    double before = 0, after = 0, mapSeconds = 0;
    int iters = 0, flipped = -1;
    if (map) {
      const SphereMapResult sa = computeSphereMap(a, {}, nullProgress()), sb = computeSphereMap(b, {}, nullProgress());
      if (sa.status == Status::Ok && sb.status == Status::Ok) {
        const FeatureMapResult m = computeFeatureCorrespondenceMap(b.F, sa.sphere, sb.sphere, r.pairs, o, nullProgress());
        before = m.meanBeforeDeg;
        after = m.meanAfterDeg;
        iters = m.iterations;
        flipped = m.flipped;
        mapSeconds = m.seconds;
      }
    }
    const std::string pair = names[i] + " / " + names[i + 1];
    std::printf("%-34s %7d %7d | %8.3f %8.3f %8.3f %8.3f %8.3f %8.4f | %8.3f | %6d %5d | %7.2f %7.2f %6d %9d %8.2f\n", pair.c_str(),
                a.faceCount(), b.faceCount(), s.at("concavity").asNumber(), s.at("regions").asNumber(), s.at("graph").asNumber(),
                s.at("points").asNumber(), s.at("alignment").asNumber(), s.at("pairing").asNumber(), total,
                static_cast<int>(r.pairs.pairs.size()), static_cast<int>(r.report.at("unmatched_regions_b").asNumber()), before,
                after, iters, flipped, mapSeconds);
    std::fflush(stdout);
  }
  std::printf("times in seconds; before/after: mean paired angle on the spheres (degrees); total(a): steps before mapping\n");
  return 0;
}
