// Benchmark of the morph path (rigid against linear), measured from what the CLI writes: for each
// pair `spheremorph-cli morph A B --features auto --frames 5 --path P --json` runs once per path,
// and the table shows the report's frames_quality (../shared/METRICS.md) at t = 0.25, 0.5, 0.75,
// its path timings, the t = 0.5 frame's bounding box against the blend of the ends' (ext.5), and
// its self-intersecting face pairs (CGAL PMP, reported only).
//   bench_morph_path [--cache DIR] [--features auto|none] [A.off B.off ...]
#include "bench/cli_morph.h"
#include "core/io/load_mesh.h"
#include "core/mesh/self_intersections.h"

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace spheremorph::core;
using spheremorph::bench::runCliMorph;

namespace {

// The t = 0.5 frame's bounding-box extents over the blend of the ends' (x, y, z), averaged: below 1
// when the in-between shrinks (limbs drawn in), above when it swells.
double extentRatio(const Mesh& start, const Mesh& mid, const Mesh& end) {
  const auto extent = [](const Mesh& m) -> Eigen::RowVector3d { return m.V.colwise().maxCoeff() - m.V.colwise().minCoeff(); };
  const Eigen::RowVector3d blend = 0.5 * (extent(start) + extent(end));
  return (extent(mid).array() / blend.array()).mean();
}

void row(const std::string& label, const std::string& path, const Json& r, double wall, const std::string& out) {
  const double faces = r.at("merged_faces").get<double>();
  const Json& timings = r.at("timings");
  const double setup = timings.value("path_setup", 0.0);
  const double perFrame = timings.at("path_frames").get<double>() / 5.0;
  std::printf("%-22s %-6s %8.0f %7.3f %9.4f", label.c_str(), path.c_str(), faces, setup, perFrame / (faces / 1e5));
  const Json& q = r.at("frames_quality");
  for (int k = 1; k <= 3; ++k) std::printf(" %7.3f", 100 * q.at(k).at("flipped").get<double>());
  for (int k = 1; k <= 3; ++k) std::printf(" %6.3f", q.at(k).at("volume_ratio").get<double>());
  std::printf(" %7.3f", 100 * q.at(2).at("collapsed").get<double>());
  std::printf(" %6.3f", q.at(2).at("edge_stretch_p99").get<double>());
  const Mesh mid = loadMesh(out + "/frame_0002.obj").mesh;
  const double extent = extentRatio(loadMesh(out + "/frame_0000.obj").mesh, mid, loadMesh(out + "/frame_0004.obj").mesh);
  std::printf(" %6.3f %8lld", extent, static_cast<long long>(countSelfIntersections(mid.V, mid.F)));
  // The share of A's area the path turns by more than half a turn (the map's twists; rigid only).
  if (r.contains("path_stats")) std::printf(" %7.2f", 100 * r.at("path_stats").at("over_half_turn_area").get<double>());
  else std::printf(" %7s", "-");
  std::printf(" %7.1f\n", wall);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv) {
  std::string cache = "/tmp/spheremorph-bench-cache", features = "auto";
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--cache") && i + 1 < argc) cache = argv[++i];
    else if (!std::strcmp(argv[i], "--features") && i + 1 < argc) features = argv[++i];
    else names.push_back(argv[i]);
  }
  if (names.empty())
    names = {"cow.off", "bull.off", "camel.off", "bear_bis.off", "dino.off", "bull.off", "cow.off", "triceratops.off"};
  if (names.size() % 2) {
    std::fprintf(stderr, "bench_morph_path: give models in pairs\n");
    return 1;
  }
  std::printf("morph path benchmark (spheremorph-cli morph --features %s --frames 5; flipped and collapsed in %%)\n",
              features.c_str());
  std::printf("%-22s %-6s %8s %7s %9s %7s %7s %7s %6s %6s %6s %7s %6s %6s %8s %7s %7s\n", "pair", "path", "merged_F", "setup_s",
              "s/fr/100k", "flip.25", "flip.5", "flip.75", "vol.25", "vol.5", "vol.75", "coll.5", "str.5", "ext.5",
              "selfX.5", "turn180", "wall_s");
  const std::string out = "/tmp/spheremorph-bench-path";
  for (std::size_t i = 0; i + 1 < names.size(); i += 2) {
    const std::string label = names[i].substr(0, names[i].find('.')) + "->" + names[i + 1].substr(0, names[i + 1].find('.'));
    for (const char* path : {"linear", "rigid"}) {
      double wall = 0;
      const Json r = runCliMorph(names[i], names[i + 1], "--features " + features + " --path " + path + " --cache '" + cache + "'", out, wall);
      if (!r.is_null()) row(label, path, r, wall, out);
    }
  }
  return 0;
}
