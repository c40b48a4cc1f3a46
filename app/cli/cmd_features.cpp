// `spheremorph-cli features`: concavity, feature regions, reduced region graph and feature points
// of one mesh (thesis §3.2.1–3.2.3).
#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/terminal_progress.h"

#include "core/common/json.h"
#include "core/common/status.h"
#include "core/features/feature_correspondence.h"
#include "core/features/region_colors.h"
#include "core/io/load_mesh.h"
#include "core/io/save_mesh.h"

#include <cstdio>
#include <optional>

namespace spheremorph::cli {

namespace {

const char* kFeaturesHelp =
    "usage: spheremorph-cli features MESH [--json FILE] [-o REGIONS.ply]\n"
    "\n"
    "Detects the features of MESH: concavity intensity (distance to the convex hull), feature\n"
    "regions grown on concavity and normal variation, the reduced region graph, and feature points\n"
    "(local extrema of the concavity).\n"
    "  --json FILE   write regions, graph edges and feature points (vertex, kind, position) as JSON\n"
    "  -o FILE       write the mesh with one vertex colour per reduced region (binary PLY)\n"
    "Exit codes: 0 ok, 1 usage, 2 unreadable mesh, 3 detection failed.\n";

} // namespace

int runFeatures(const std::vector<std::string>& argv) {
  int exitCode = kOk;
  const std::optional<Args> parsed = parseCommand("features", kFeaturesHelp, argv, std::set<std::string>{},
                                                   std::set<std::string>{"--json", "-o"}, exitCode);
  if (!parsed) return exitCode;
  const Args& args = *parsed;
  if (args.positional().size() != 1) {
    return usageError("features", "expected exactly one MESH", kFeaturesHelp);
  }
  const std::string path = args.positional()[0];
  core::LoadResult loaded;
  try {
    loaded = core::loadMesh(path);
  } catch (const core::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kBadInput;
  }
  const core::Mesh& mesh = loaded.mesh;
  core::FeatureAnalysis a;
  {
    TerminalProgress progress;  // bar on a terminal, Ctrl-C cancels
    a = core::computeFeatureAnalysis(mesh, {}, progress);
  }
  if (a.status != core::Status::Ok) {
    std::fprintf(stderr, "%s: %s\n", path.c_str(), a.message.c_str());
    return static_cast<int>(a.status);
  }
  std::printf("%s: %s\n", path.c_str(), a.message.c_str());
  for (std::size_t i = 0; i < a.graph.reduced.nodes.size(); ++i) {
    const core::RegionNode& n = a.graph.reduced.nodes[i];
    std::printf("  region %zu: %.1f%% of the area, %d vertices, degree %d\n", i, 100 * n.areaFraction, n.vertexCount, n.degree);
  }
  int convex = 0;
  for (const auto& p : a.points.points) convex += p.kind == core::FeaturePointKind::Convex;
  std::printf("  feature points: %d convex, %d concave\n", convex, static_cast<int>(a.points.points.size()) - convex);
  core::Json report = core::featureAnalysisJson(a, mesh);
  report["file"] = path;
  if (auto out = args.value("-o")) {
    core::saveColouredPly(mesh, core::regionVertexColours(a.graph.reducedRegions), *out);
    std::printf("  regions written to %s\n", out->c_str());
  }
  if (auto json = args.value("--json")) core::writeFileAtomically(*json, core::jsonText(report));
  return kOk;
}

} // namespace spheremorph::cli
