#include "app/cli/morph_args.h"

#include "app/cli/args.h"

#include <cstdio>

namespace spheremorph::cli {

namespace {

const char* kHelp =
    "usage: spheremorph-cli morph A B --frames N --out DIR [--format obj|ply|gltf]\n"
    "                             [--features auto|none|PAIRS.csv] [--auto-pairs extremities|feature-points]\n"
    "                             [--landmarks A_FILE B_FILE]\n"
    "                             [--epsilon-deg E] [--feature-solver barrier|ipopt] [--cache DIR]\n"
    "                             [--map low-distortion|thesis] [--path rigid|linear] [--json FILE]\n"
    "                             [--max-error E] [--overlay relaxed|exact] [--same-mesh index|map]\n"
    "                             [--repair [--keep-largest]]\n"
    "\n"
    "Morphs model A into model B: maps both onto the sphere, merges the two topologies into one\n"
    "mesh that is both A and B, and writes the morph to DIR.\n"
    "  --frames    number of frames N >= 2; frame 0 is A, frame N-1 is B\n"
    "  --out       output folder (created if missing)\n"
    "  --format    obj (default) or ply: DIR/frame_0000.obj ... one file per frame with the same\n"
    "              connectivity; gltf: one file DIR/morph.gltf whose morph targets and animation\n"
    "              play the path (key frames blended within 0.1 % of the diagonal)\n"
    "  --features  auto (default): feature regions, automatic alignment of B to A and automatic\n"
    "              pairs, then B's map is optimised towards A's (thesis chapter 3)\n"
    "              none: no automatic features; a plain overlay of the two sphere maps, or, with\n"
    "              --landmarks, B's map optimised towards A's for the given pairs only\n"
    "              PAIRS.csv: like auto, but only the pairs in the file (a_vertex,b_vertex[,name])\n"
    "  --auto-pairs  how --features auto pairs: extremities (default; the tips of the models'\n"
    "              protrusions, paired by geodesic distances and handedness, whatever the poses) or\n"
    "              feature-points (the thesis's feature points in matched regions, section 3.2.3)\n"
    "  --landmarks landmark files of A and of B (MeshLab .pp picked points, paired by name, or\n"
    "              vertex-index lists, paired by order); added to the pairs\n"
    "  --map       how B's map is made to agree with A's: low-distortion (default; every pair exact,\n"
    "              the stretch between the two surfaces minimised) or thesis (the thesis's\n"
    "              ε-constrained feature map, section 3.2.4, for comparison)\n"
    "  --epsilon-deg  --map thesis: freedom of every edge's arc (default 0.5)\n"
    "  --feature-solver  --map thesis: optimiser of the feature map: barrier (default, the tailored log-barrier\n"
    "              Newton method) or ipopt (the reference; much slower on large models)\n"
    "  --path      how the in-betweens move: rigid (default; every coherent part turns and\n"
    "              stretches as rigidly as it can, as-rigid-as-possible interpolation) or linear\n"
    "              (every vertex on a straight line, the thesis)\n"
    "  --max-error compact the merged mesh: collapse its edges while frame 0 stays within E of A\n"
    "              and the last frame within E of B, both ways (E a fraction of each model's\n"
    "              bounding-box diagonal, e.g. 0.001); 0 (default) keeps the exact overlay\n"
    "  --overlay   relaxed (default): the merged vertices move within their triangles and edges on\n"
    "              the other model so that the map between the two surfaces stretches less (frame 0\n"
    "              stays A, the last frame B); exact: every merged vertex where the two sphere maps\n"
    "              put it (the thesis)\n"
    "  --same-mesh two models with the same faces (poses or edits of one mesh): index (default)\n"
    "              morphs vertex i of A into vertex i of B, the merged mesh is the mesh itself;\n"
    "              map: mapped like any two models. A given pair of two different vertices, or\n"
    "              models with different faces, take the map\n"
    "  --cache     reuse / store sphere maps in DIR\n"
    "  --repair    repair both models first, as 'info --repair' does (the changes go in the report's\n"
    "              \"repairs\"); --keep-largest also drops all but each model's largest component\n"
    "  --json      write the report (features, merged_vertices, merged_faces, intersections,\n"
    "              timings, spheremap_a, spheremap_b, features_report, map, low_distortion_map,\n"
    "              feature_map, b_transform,\n"
    "              compaction (with --max-error), overlay_relaxation (relaxed overlay), peak_memory_mb, map_distortion, path, path_stats, frames_quality, a_vertex_to_merged,\n"
    "              b_vertex_to_merged)\n"
    "Exit codes: 0 ok, 1 usage, 2 bad input, 3 computation failed, 4 cancelled.\n";

// Takes "--landmarks A_FILE B_FILE" (two values) out of `argv`; the generic parser takes the rest.
std::string takeLandmarks(std::vector<std::string>& argv, std::vector<std::string>& landmarks) {
  std::vector<std::string> rest;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    if (argv[i] != "--landmarks") {
      rest.push_back(argv[i]);
      continue;
    }
    if (i + 2 >= argv.size()) return "--landmarks needs two files (A's and B's)";
    if (!landmarks.empty()) return "--landmarks given twice; give one file for A and one for B";
    landmarks = {argv[i + 1], argv[i + 2]};
    i += 2;
  }
  argv = std::move(rest);
  return "";
}

// Fills `r` from the parsed flags; returns a usage error's reason, or "".
std::string readFlags(const Args& args, MorphRequest& r) {
  if (args.positional().size() != 2) return "expected two models A and B";
  if (!args.value("--out")) return "--out DIR is required";
  if (!args.value("--frames")) return "--frames N is required";
  const double n = args.number("--frames", 0);
  if (n != static_cast<int>(n) || n < 2) return "--frames must be a whole number >= 2";
  r.pathA = args.positional()[0];
  r.pathB = args.positional()[1];
  r.output = {*args.value("--out"), static_cast<int>(n), args.value("--format").value_or("obj")};
  const std::string& format = r.output.format;
  if (format != "obj" && format != "ply" && format != "gltf") return "unknown --format '" + format + "' (obj, ply or gltf)";
  if (args.all("--features").size() > 1) return "--features given more than once";
  r.features = args.value("--features").value_or("auto");
  r.options.features = r.features != "none";
  r.options.autoPairs = r.features == "auto";
  if (r.features != "auto" && r.features != "none") r.pairsFile = r.features;
  r.options.featureEpsilonDeg = args.number("--epsilon-deg", r.options.featureEpsilonDeg);
  if (!(r.options.featureEpsilonDeg > 0 && r.options.featureEpsilonDeg <= 90)) return "--epsilon-deg must be in (0, 90]";
  if (auto v = args.value("--feature-solver"); v && !core::parseFeatureMapSolver(*v, r.options.featureSolver))
    return "unknown --feature-solver '" + *v + "' (barrier or ipopt)";
  if (auto v = args.value("--auto-pairs")) {
    if (r.features != "auto") return "--auto-pairs chooses how --features auto pairs; drop it or use --features auto";
    if (!core::parseAutoPairMethod(*v, r.options.pairMethod)) return "unknown --auto-pairs '" + *v + "' (extremities or feature-points)";
  }
  if (auto v = args.value("--map"); v && !core::parseInterSurfaceMethod(*v, r.options.map))
    return "unknown --map '" + *v + "' (low-distortion or thesis)";
  // Without automatic features or given pairs there is no feature map for these flags to tune.
  for (const char* flag : {"--epsilon-deg", "--feature-solver"}) {
    if (r.features == "none" && r.landmarks.empty() && args.value(flag))
      return std::string(flag) + " tunes the feature map, which --features none without --landmarks does not run; "
                                 "drop it or give pairs";
    if (r.options.map != core::InterSurfaceMethod::Thesis && args.value(flag))
      return std::string(flag) + " tunes the thesis's feature map; add --map thesis or drop it";
  }
  if (auto v = args.value("--path"); v && !core::parsePathMethod(*v, r.options.path))
    return "unknown --path '" + *v + "' (rigid or linear)";
  r.options.maxError = args.number("--max-error", 0);
  if (!(r.options.maxError >= 0 && r.options.maxError < 0.1)) return "--max-error must be in [0, 0.1)";
  if (auto v = args.value("--overlay"); v && !core::parseOverlay(*v, r.options.relaxOverlay))
    return "unknown --overlay '" + *v + "' (relaxed or exact)";
  if (auto v = args.value("--same-mesh"); v && !core::parseSameMesh(*v, r.options.sameMeshByIndex))
    return "unknown --same-mesh '" + *v + "' (index or map)";
  r.repair = args.flag("--repair");
  r.keepLargest = args.flag("--keep-largest");
  if (r.keepLargest && !r.repair) return "--keep-largest needs --repair";
  r.json = args.value("--json");
  r.cacheDir = args.value("--cache").value_or("");
  return "";
}

} // namespace

std::optional<MorphRequest> parseMorphRequest(const std::vector<std::string>& argvIn, int& exitCode) {
  std::vector<std::string> argv = argvIn;
  MorphRequest r;
  std::string why = takeLandmarks(argv, r.landmarks);
  if (!why.empty()) {
    exitCode = usageError("morph", why, kHelp);
    return std::nullopt;
  }
  const std::optional<Args> args =
      parseCommand("morph", kHelp, argv, {"--repair", "--keep-largest"},
                   {"--frames", "--out", "--format", "--features", "--json", "--cache", "--epsilon-deg", "--feature-solver",
                    "--path", "--map", "--max-error", "--auto-pairs", "--overlay", "--same-mesh"},
                   exitCode);
  if (!args) return std::nullopt;
  try {
    why = readFlags(*args, r);
  } catch (const UsageError& e) {
    why = e.what();
  }
  if (!why.empty()) {
    exitCode = usageError("morph", why, kHelp);
    return std::nullopt;
  }
  return r;
}

} // namespace spheremorph::cli
