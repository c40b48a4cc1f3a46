// Benchmark of the compact merged mesh (issue 17 item 2), measured from what the CLI writes: for each
// pair `spheremorph-cli morph A B --frames 5 --max-error E --json` with E = 0 (the exact overlay) and
// the bounds given, the merged faces against 2 (F_A + F_B), the two-sided distances of frame 0 to A
// and of the last frame to aligned B measured here from the written frames (vertices and four
// samples per face, both ways, as fractions of each model's diagonal), the compaction's seconds, the
// map distortion and the flipped faces at t = 0.5 (../shared/METRICS.md).
//   bench_compact [--cache DIR] [--errors E1,E2,...] [A.off B.off ...]
#include "bench/cli_morph.h"
#include "core/io/load_mesh.h"
#include "core/mesh/surface_distance.h"

#include <cstring>
#include <sstream>
#include <vector>

using namespace spheremorph::core;
using spheremorph::bench::runCliMorph;
using spheremorph::bench::samplePath;

namespace {

// B moved by the report's b_transform (a 4x4 row-major array), as the last frame holds it.
Mesh alignedB(const Mesh& b, const Json& report) {
  Eigen::Matrix4d T;
  const Json& rows = report.at("b_transform");
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) T(i, j) = rows.at(i).at(j).get<double>();
  return transformedMesh(b, T);
}

void row(const std::string& label, double E, const Mesh& a, const Mesh& b, const Json& r, const std::string& out, double wall) {
  LoadOptions lo;
  lo.weldSeams = false;
  const Mesh first = loadMesh(out + "/frame_0000.obj", lo).mesh, last = loadMesh(out + "/frame_0004.obj", lo).mesh;
  const Mesh bAligned = alignedB(b, r);
  const TwoSidedDistance da = twoSidedDistance(first.V, first.F, a.V, a.F, boundingBoxDiagonal(a.V));
  const TwoSidedDistance db = twoSidedDistance(last.V, last.F, bAligned.V, bAligned.F, boundingBoxDiagonal(bAligned.V));
  const double faces = r.at("merged_faces").get<double>(), budget = 2.0 * (a.faceCount() + b.faceCount());
  std::printf("%-20s %7.4f %8.0f %8.0f %5.2f %9.5f %9.5f %9.5f %9.5f %7.2f %7.3f %7.3f %7.1f\n", label.c_str(), E, faces,
              budget, faces / budget, da.toModel.max, da.fromModel.max, db.toModel.max, db.fromModel.max,
              r.contains("compaction") ? r.at("compaction").at("seconds").get<double>() : 0.0,
              r.at("map_distortion").at("mean").get<double>(), 100 * r.at("frames_quality").at(2).at("flipped").get<double>(), wall);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv) {
  std::string cache = "/tmp/spheremorph-bench-cache";
  std::vector<double> errors = {0.0005, 0.001, 0.002};
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--cache") && i + 1 < argc) {
      cache = argv[++i];
    } else if (!std::strcmp(argv[i], "--errors") && i + 1 < argc) {
      errors.clear();
      std::stringstream list(argv[++i]);
      for (std::string e; std::getline(list, e, ',');) errors.push_back(std::stod(e));
    } else {
      names.push_back(argv[i]);
    }
  }
  if (names.empty())
    names = {"cow.off", "bull.off", "camel.off", "bear_bis.off", "dino.off", "bull.off", "cow.off", "triceratops.off"};
  if (names.size() % 2) {
    std::fprintf(stderr, "bench_compact: give models in pairs\n");
    return 1;
  }
  std::printf("compact merged mesh (spheremorph-cli morph --frames 5 --max-error E; distances in fractions of the diagonal, flipped in %%)\n");
  std::printf("%-20s %7s %8s %8s %5s %9s %9s %9s %9s %7s %7s %7s %7s\n", "pair", "E", "merged_F", "2(FA+FB)", "ratio",
              "A:to", "A:from", "B:to", "B:from", "comp_s", "distort", "flip.5", "wall_s");
  errors.insert(errors.begin(), 0.0);
  const std::string out = "/tmp/spheremorph-bench-compact";
  for (std::size_t i = 0; i + 1 < names.size(); i += 2) {
    const std::string label = names[i].substr(0, names[i].find('.')) + "->" + names[i + 1].substr(0, names[i + 1].find('.'));
    const Mesh a = loadMesh(samplePath(names[i])).mesh, b = loadMesh(samplePath(names[i + 1])).mesh;
    for (double E : errors) {
      double wall = 0;
      char flags[256];
      std::snprintf(flags, sizeof flags, "--max-error %.6g --cache '%s'", E, cache.c_str());
      const Json r = runCliMorph(names[i], names[i + 1], flags, out, wall);
      if (!r.is_null()) row(label, E, a, b, r, out, wall);
    }
  }
  return 0;
}
