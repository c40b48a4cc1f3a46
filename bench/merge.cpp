// Benchmark of the merged topology (thesis §2.3): merge time and size for CGAL sample pairs from
// 2k to 75k faces and for random convex hulls of growing size (cost against E_A + E_B + I).
//   bench_merge [--cache DIR] [--repeat N] [A.off B.off ...]
// Sphere maps come from computeSphereMap (cached in DIR, default /tmp/spheremorph-bench-cache).
// Wall times are the fastest of N runs; cpu_s is the process CPU time of the fastest run (both
// walk threads), which is what to read when other work shares the machine.
#include "core/common/memory.h"
#include "core/io/load_mesh.h"
#include "core/merge/merge_maps.h"
#include "core/merge/sphere_samples.h"
#include "core/mesh/connectivity.h"
#include "core/sphere/sphere_map.h"

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace spheremorph::core;

namespace {


int edgeCount(const Mesh& m) { return static_cast<int>(m.F.rows()) * 3 / 2; }

void row(const char* name, const Mesh& a, const MatX3d& sa, const Mesh& b, const MatX3d& sb, int repeat) {
  MergeResult best;
  double bestCpu = 0;
  for (int i = 0; i < repeat; ++i) {
    const std::clock_t c0 = std::clock();
    MergeResult r = mergeSphereMaps(a, sa, b, sb, {});
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    if (i == 0 || cpu < bestCpu) bestCpu = cpu;
    if (r.status != Status::Ok) {
      std::printf("%-28s FAILED: %s\n", name, r.message.c_str());
      return;
    }
    if (i == 0 || r.stats.totalSeconds < best.stats.totalSeconds) best = std::move(r);
  }
  const MergeStats& s = best.stats;
  const int mf = best.merged.faceCount();
  std::printf("%-28s %7d %7d %8d %8d %8d %8d %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f %5d\n", name, a.faceCount(),
              b.faceCount(), edgeCount(a) + edgeCount(b) + s.intersections, best.merged.vertexCount(), mf,
              s.intersections, s.walkSeconds, s.buildSeconds, s.attributeSeconds, s.checkSeconds, s.totalSeconds,
              s.totalSeconds / (mf / 1e5), bestCpu, s.sphereDegenerateFaces);
  std::fflush(stdout);
}

void header() {
  std::printf("%-28s %7s %7s %8s %8s %8s %8s %7s %7s %7s %7s %7s %7s %7s %5s\n", "pair", "F_A", "F_B", "E_A+E_B+I",
              "merged_V", "merged_F", "I", "walk_s", "build_s", "attr_s", "check_s", "total_s", "s/100kF", "cpu_s",
              "degen");
}

} // namespace

int main(int argc, char** argv) {
  std::string cache = "/tmp/spheremorph-bench-cache";
  int repeat = 3;
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--cache") && i + 1 < argc) cache = argv[++i];
    else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else names.push_back(argv[i]);
  }
  const bool custom = !names.empty();
  if (!custom)
    names = {"cactus.off", "hand.off",     "cow.off",   "triceratops.off", "cow.off",      "bull.off",
             "dino.off",   "homer.off",    "camel.off", "bear.off",        "armadillo.off", "diplodocus.off",
             "man.off",    "bunny00.off"};
  if (names.size() % 2) {
    std::fprintf(stderr, "bench_merge: give models in pairs\n");
    return 1;
  }
  std::printf("merge benchmark (min of %d runs; times in seconds; 2 walk threads)\n", repeat);
  header();
  SphereMapOptions so;
  so.cacheDir = cache;
  for (std::size_t i = 0; i < names.size(); i += 2) {
    Mesh m[2];
    MatX3d s[2];
    bool ok = true;
    for (int k = 0; k < 2 && ok; ++k) {
      const std::string& n = names[i + k];
      const std::string path = n.find('/') != std::string::npos ? n : std::string(SPHEREMORPH_DATA_DIR) + "/" + n;
      m[k] = loadMesh(path).mesh;
      const SphereMapResult r = computeSphereMap(m[k], so);
      if (r.status != Status::Ok) {
        std::printf("%s: sphere map failed: %s\n", n.c_str(), r.message.c_str());
        ok = false;
      }
      s[k] = r.sphere;
    }
    if (!ok) continue;
    const std::string label = names[i].substr(0, names[i].find('.')) + "+" + names[i + 1].substr(0, names[i + 1].find('.'));
    row(label.c_str(), m[0], s[0], m[1], s[1], repeat);
  }
  if (!custom) {
    std::printf("\nrandom convex hulls (central projection is the sphere map)\n");
    header();
    for (int n : {1000, 2000, 4000, 8000, 16000, 32000}) {
      const Mesh a = makeRandomSphereHull(n, 1), b = makeRandomSphereHull(n + n / 3, 2);
      row(("hull" + std::to_string(n) + "+hull" + std::to_string(n + n / 3)).c_str(), a, a.V, b, b.V, repeat);
    }
  }
  std::printf("\npeak resident memory %.1f MB\n", peakResidentMegabytes());
  return 0;
}
