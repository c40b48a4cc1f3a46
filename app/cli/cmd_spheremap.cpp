// `spheremorph-cli spheremap`: map a closed genus-0 mesh onto the unit sphere (thesis §2.2).
#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/terminal_progress.h"

#include "core/common/json.h"
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/io/load_mesh.h"
#include "core/io/save_mesh.h"
#include "core/mesh/validate.h"
#include "core/sphere/sphere_map.h"

#include <cstdio>
#include <optional>

namespace spheremorph::cli {

namespace {

const char* kHelp =
    "usage: spheremorph-cli spheremap MESH -o OUT.obj|OUT.ply [--init laplace|thermal|progressive]\n"
    "                                 [--solver tailored|ipopt|brechbuhler|none] [--epsilon E]\n"
    "                                 [--max-iterations N] [--threads N] [--cache DIR] [--json FILE]\n"
    "\n"
    "Maps MESH (closed, genus 0) onto the unit sphere without fold-overs and writes it with its\n"
    "vertices on the sphere, same vertex order and faces as the input.\n"
    "  --init      initial map: progressive (default: multi-resolution, fold-free by\n"
    "              construction), laplace (thesis smoothing), thermal (Brechbuehler's\n"
    "              latitude/longitude). laplace and thermal fall back to progressive when they\n"
    "              fail (collapse, folds, degeneracy).\n"
    "  --solver    tailored (default, fast barrier method), ipopt (thesis eq. 2.4-2.6 with exact\n"
    "              Hessians), brechbuhler (eq. 2.1-2.3, for comparison), none (initial map only)\n"
    "  --epsilon   orientation margin on det[a b c] (default 0.25*4*pi/#faces)\n"
    "  --cache     reuse / store maps in DIR, keyed by the mesh content and the options\n"
    "  --json      write the report (vertices, faces, init, times, objective, certificate, ...)\n"
    "Exit codes: 0 ok, 1 usage, 2 bad input, 3 mapping failed, 4 cancelled.\n";

} // namespace

int runSpheremap(const std::vector<std::string>& argv) {
  int exitCode = kOk;
  const std::optional<Args> parsed = parseCommand("spheremap", kHelp, argv, std::set<std::string>{},
                   std::set<std::string>{"-o", "--init", "--solver", "--epsilon", "--json", "--cache",
                                         "--max-iterations", "--threads"}, exitCode);
  if (!parsed) return exitCode;
  const Args& args = *parsed;
  auto usage = [&](const std::string& why) { return usageError("spheremap", why, kHelp); };
  if (args.positional().size() != 1) return usage("expected exactly one MESH");
  if (!args.value("-o")) return usage("-o OUT is required");
  core::SphereMapOptions options;
  if (auto v = args.value("--init"); v && !core::parseInitialMapMethod(*v, options.init))
    return usage("unknown --init '" + *v + "'");
  if (auto v = args.value("--solver"); v && !core::parseSphereSolver(*v, options.solver))
    return usage("unknown --solver '" + *v + "'");
  try {
    options.epsilon = args.number("--epsilon", -1);
    options.maxIterations = static_cast<int>(args.number("--max-iterations", options.maxIterations));
    options.threads = static_cast<int>(args.number("--threads", options.threads));
  } catch (const UsageError& e) {
    return usage(e.what());
  }
  if (args.value("--epsilon") && !(options.epsilon > 0)) return usage("--epsilon must be positive");
  if (options.maxIterations < 1 || options.threads < 1) return usage("--max-iterations and --threads must be >= 1");
  if (auto v = args.value("--cache")) options.cacheDir = *v;
  options.log = [](core::LogLevel level, const std::string& line) {
    if (level != core::LogLevel::Debug) std::fprintf(stderr, "%s\n", line.c_str());
  };

  core::LoadResult loaded;
  try {
    loaded = core::loadMesh(args.positional()[0]);
  } catch (const core::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kBadInput;
  }
  const core::Mesh& mesh = loaded.mesh;
  const std::string problem = core::morphabilityProblem(core::validateMesh(mesh));
  if (!problem.empty()) {
    std::fprintf(stderr, "%s: %s (try 'spheremorph-cli info --repair')\n", mesh.name.c_str(), problem.c_str());
    return kBadInput;
  }

  std::optional<TerminalProgress> progress(std::in_place);
  const core::SphereMapResult r = core::computeSphereMap(mesh, options, *progress);
  progress.reset();  // restores Ctrl-C and clears the bar before printing

  core::Json report = core::sphereMapReportJson(r, mesh);
  report["file"] = args.positional()[0];
  int code = static_cast<int>(r.status);
  try {
    if (r.status == core::Status::Ok) {
      core::Mesh out = mesh;
      out.V = r.sphere;
      out.N = r.sphere;  // the unit sphere's normals are its positions
      out.T.resize(0, 4);
      core::saveMesh(out, *args.value("-o"));
      std::printf("%s\n", r.message.c_str());
      std::printf("  init %s%s %.2f s, %s %d iterations %.2f s, objective %.6g, flipped %d, degenerate %d, "
                  "area ratio p1 %.3g p99 %.3g\n",
                  core::initialMapName(r.initUsed), r.fallbackUsed ? " (fallback)" : "", r.initSeconds,
                  core::sphereSolverName(r.solver), r.iterations, r.optimizeSeconds, r.objective, r.flipped,
                  r.degenerate, r.areaRatioP01, r.areaRatioP99);
    } else {
      std::fprintf(stderr, "%s\n", r.message.c_str());
    }
    if (auto j = args.value("--json")) core::writeFileAtomically(*j, core::jsonText(report));
  } catch (const core::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kFailed;
  }
  return code;
}

} // namespace spheremorph::cli
