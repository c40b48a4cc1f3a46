// Benchmark of the two ways of pairing automatically, measured from what the CLI writes: for each
// pair of models, `spheremorph-cli morph A B --features auto --auto-pairs M` for M = feature-points
// (the thesis's pairs) and extremities (the default). Prints the tips found, then per method the
// method the report says was used (extremities fall back to feature points when they turn B by more
// than 45° against the alignment: "rot"), the pairs, the map distortion (mean, p95; METRICS.md) and
// flipped faces at t = 0.25 / 0.5 / 0.75 (in %).
//   bench_extremity_pairs [--cache DIR] [A.off B.off ...]
#include "bench/cli_morph.h"
#include "core/features/extremities.h"
#include "core/io/load_mesh.h"

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace spheremorph::core;
using spheremorph::bench::runCliMorph;
using spheremorph::bench::samplePath;

namespace {

void row(const std::string& label, const char* method, const Json& r, double wall) {
  if (r.is_null()) return;
  const Json& d = r.at("map_distortion");
  const Json& q = r.at("frames_quality");
  const Json& pairs = r.at("features_report").at("pairs");
  const std::string used = pairs.at("method").get<std::string>();
  std::printf("%-22s %-15s %-15s %6.1f %5d %7.2f %7.1f", label.c_str(), method, used.c_str(),
              pairs.at("extremity_rotation_deg").get<double>(), pairs.at("enabled").get<int>(), d.at("mean").get<double>(),
              d.at("p95").get<double>());
  for (int k = 1; k <= 3; ++k) std::printf(" %7.2f", 100 * q.at(k).at("flipped").get<double>());
  std::printf(" %7.1f\n", wall);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv) {
  std::string cache = "/tmp/spheremorph-bench-cache";
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--cache") && i + 1 < argc) cache = argv[++i];
    else names.push_back(argv[i]);
  }
  if (names.empty())
    names = {"cow.off", "bull.off", "camel.off", "bear_bis.off", "dino.off", "bull.off", "cow.off", "triceratops.off"};
  if (names.size() % 2) {
    std::fprintf(stderr, "bench_extremity_pairs: give models in pairs\n");
    return 1;
  }
  const std::string out = "/tmp/spheremorph-bench-extremities";
  std::printf("automatic pairs: feature points against extremities (spheremorph-cli morph --frames 5; flipped in %%)\n");
  std::printf("%-22s %-15s %-15s %6s %5s %7s %7s %7s %7s %7s %7s\n", "pair", "--auto-pairs", "used", "rot", "pairs", "dist",
              "p95", "flip.25", "flip.5", "flip.75", "wall_s");
  for (std::size_t i = 0; i + 1 < names.size(); i += 2) {
    const std::string label = names[i].substr(0, names[i].find('.')) + "->" + names[i + 1].substr(0, names[i + 1].find('.'));
    const std::size_t ta = findExtremities(loadMesh(samplePath(names[i])).mesh).vertices.size();
    const std::size_t tb = findExtremities(loadMesh(samplePath(names[i + 1])).mesh).vertices.size();
    std::printf("%-22s tips %zu and %zu\n", label.c_str(), ta, tb);
    for (const char* method : {"feature-points", "extremities"}) {
      double wall = 0;
      const Json r = runCliMorph(names[i], names[i + 1], std::string("--features auto --auto-pairs ") + method + " --cache '" + cache + "'", out, wall);
      row(label, method, r, wall);
    }
  }
  return 0;
}
