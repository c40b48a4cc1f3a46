// `spheremorph-cli info`: load a mesh, validate it, optionally repair it, print the report.
#include "app/cli/args.h"
#include "app/cli/commands.h"

#include "core/common/json.h"
#include "core/common/status.h"
#include "core/io/load_mesh.h"
#include "core/io/save_mesh.h"
#include "core/mesh/repair.h"
#include "core/mesh/validate.h"

#include <cstdio>
#include <optional>

namespace spheremorph::cli {

namespace {

const char* kHelp =
    "usage: spheremorph-cli info MESH [--repair] [--keep-largest] [-o REPAIRED] [--json FILE]\n"
    "\n"
    "Validates MESH for morphing: vertices, faces, components, holes, non-manifold edges and\n"
    "vertices, duplicate and degenerate faces, orientation, Euler characteristic and genus.\n"
    "  --repair         drop degenerate/duplicate faces, orient consistently, cut non-manifold\n"
    "                   edges and vertices apart, weld open edges, fill holes, orient outward\n"
    "                   (CGAL PMP; each change is listed); the report is of the repaired mesh,\n"
    "                   and what to try next when it is still not morphable\n"
    "  --keep-largest   with --repair: keep only the largest component\n"
    "  -o FILE          with --repair: write the repaired mesh (.obj, .ply, .off, .gltf, .glb)\n"
    "  --json FILE      also write the report as JSON\n"
    "Exit codes: 0 closed genus-0 (morphable), 1 usage, 2 unreadable or not morphable.\n";

core::Json reportJson(const core::ValidationReport& r) {
  return {{"vertices", r.vertices},
          {"faces", r.faces},
          {"edges", r.edges},
          {"components", r.components},
          {"boundary_edges", r.boundaryEdges},
          {"boundary_loops", r.boundaryLoops},
          {"nonmanifold_edges", r.nonManifoldEdges},
          {"nonmanifold_vertices", r.nonManifoldVertices},
          {"duplicate_faces", r.duplicateFaces},
          {"degenerate_faces", r.degenerateFaces},
          {"unreferenced_vertices", r.unreferencedVertices},
          {"invalid_coordinates", r.invalidCoordinates},
          {"consistently_oriented", r.consistentlyOriented},
          {"outward", r.outward},
          {"flat", r.flat},
          {"euler", r.euler},
          {"genus", r.genus >= 0 ? core::Json(r.genus) : core::Json()},
          {"closed", r.closed},
          {"manifold", r.manifold},
          {"genus0", r.genus0},
          {"problems", r.problems}};
}

void printReport(const std::string& name, const core::ValidationReport& r) {
  std::printf("%s\n", name.c_str());
  std::printf("  vertices %d, faces %d, edges %d, components %d\n", r.vertices, r.faces, r.edges, r.components);
  std::printf("  boundary loops %d (%d edges), non-manifold edges %d, non-manifold vertices %d\n", r.boundaryLoops,
              r.boundaryEdges, r.nonManifoldEdges, r.nonManifoldVertices);
  std::printf("  duplicate faces %d, degenerate faces %d, unused vertices %d, invalid coordinates %d\n",
              r.duplicateFaces, r.degenerateFaces, r.unreferencedVertices, r.invalidCoordinates);
  std::printf("  oriented %s, outward %s, Euler characteristic %d, genus %s\n", r.consistentlyOriented ? "yes" : "no",
              r.outward ? "yes" : "no", r.euler, r.genus >= 0 ? std::to_string(r.genus).c_str() : "undefined");
}

} // namespace

int runInfo(const std::vector<std::string>& argv) {
  int exitCode = kOk;
  const std::optional<Args> parsed = parseCommand("info", kHelp, argv, std::set<std::string>{"--repair", "--keep-largest"},
                                                   std::set<std::string>{"--json", "-o"}, exitCode);
  if (!parsed) return exitCode;
  const Args& args = *parsed;
  if (args.positional().size() != 1) {
    return usageError("info", "expected exactly one MESH", kHelp);
  }
  if ((args.value("-o") || args.flag("--keep-largest")) && !args.flag("--repair")) {
    return usageError("info", "-o and --keep-largest need --repair", kHelp);
  }
  const std::string path = args.positional()[0];
  core::LoadResult loaded;
  try {
    loaded = core::loadMesh(path);
  } catch (const core::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kBadInput;
  }
  const std::string& name = loaded.mesh.name;
  for (const auto& note : loaded.notes) std::printf("%s: note: %s\n", name.c_str(), note.c_str());

  core::Json json = {{"file", path}, {"format", loaded.format}, {"notes", loaded.notes}};

  core::Mesh mesh = loaded.mesh;
  core::Json repairs = core::Json::array();
  core::RepairOptions options;
  if (args.flag("--repair")) {
    const core::ValidationReport before = core::validateMesh(mesh);
    options.keepLargestComponent = args.flag("--keep-largest");
    core::RepairResult repaired = core::repairMesh(mesh, options);
    for (const auto& r : repaired.repairs) {
      std::printf("%s: repaired: %s\n", name.c_str(), r.c_str());
      repairs.push_back(r);
    }
    if (repaired.repairs.empty()) std::printf("%s: nothing to repair\n", name.c_str());
    json["before_repair"] = reportJson(before);
    mesh = std::move(repaired.mesh);
  }
  const core::ValidationReport report = core::validateMesh(mesh);
  printReport(name, report);
  core::Json out = reportJson(report);
  out.update(json);
  out["repairs"] = repairs;
  const std::string problem = core::morphabilityProblem(report);
  out["morphable"] = problem.empty();

  int code = kOk;
  if (problem.empty()) {
    std::printf("%s: closed genus-0 surface, ready to morph\n", name.c_str());
  } else {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), problem.c_str());
    for (const auto& p : report.problems)
      if (p != problem) std::fprintf(stderr, "%s: also: %s\n", name.c_str(), p.c_str());
    if (!args.flag("--repair") && core::repairMayHelp(report)) {
      std::fprintf(stderr, "%s: 'info --repair' fixes what can be fixed\n", name.c_str());
    } else {
      const core::RepairAdvice advice = core::repairAdvice(report, options);
      if (!advice.text.empty())
        std::fprintf(stderr, "%s: try: %s%s\n", name.c_str(), advice.text.c_str(), advice.keepLargest ? " (--keep-largest)" : "");
      out["advice"] = advice.text;
    }
    code = kBadInput;
  }
  try {
    if (auto o = args.value("-o")) {
      core::saveMesh(mesh, *o);
      std::printf("%s: wrote %s\n", name.c_str(), o->c_str());
    }
    if (auto j = args.value("--json")) core::writeFileAtomically(*j, core::jsonText(out));
  } catch (const core::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kFailed;
  }
  return code;
}

} // namespace spheremorph::cli
