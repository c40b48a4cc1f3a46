// `spheremorph-cli morph`: morph model A into model B (thesis §2.3): map both onto the sphere,
// merge the two topologies, and export the frames.
#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/terminal_progress.h"

#include "core/common/json.h"
#include "core/common/parallel_for.h"
#include "core/common/parallel_progress.h"
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/export/morph_export.h"
#include "core/features/feature_correspondence.h"
#include "core/features/feature_pairs.h"
#include "core/io/load_mesh.h"
#include "core/io/save_mesh.h"
#include "core/merge/merge_maps.h"
#include "core/mesh/validate.h"
#include "core/morph/map_distortion.h"
#include "core/morph/morph_path.h"
#include "core/sphere/sphere_map.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

namespace spheremorph::cli {

namespace {

const char* kHelp =
    "usage: spheremorph-cli morph A B --frames N --out DIR [--format obj|ply|gltf]\n"
    "                             [--features auto|none|PAIRS.csv] [--landmarks A_FILE B_FILE]\n"
    "                             [--epsilon-deg E] [--feature-solver barrier|ipopt] [--cache DIR]\n"
    "                             [--path rigid|linear] [--json FILE]\n"
    "\n"
    "Morphs model A into model B: maps both onto the sphere, merges the two topologies into one\n"
    "mesh that is both A and B, and writes the morph to DIR.\n"
    "  --frames    number of frames N >= 2; frame 0 is A, frame N-1 is B\n"
    "  --out       output folder (created if missing)\n"
    "  --format    obj (default) or ply: DIR/frame_0000.obj ... one file per frame with the same\n"
    "              connectivity; gltf: one file DIR/morph.gltf with B as a morph target\n"
    "  --features  none (default): plain overlay of the two sphere maps\n"
    "              auto: feature regions, automatic alignment of B to A and feature-point pairs,\n"
    "              then B's map is optimised towards A's (thesis chapter 3)\n"
    "              PAIRS.csv: like auto, but only the pairs in the file (a_vertex,b_vertex[,name])\n"
    "  --landmarks landmark files of A and of B (MeshLab .pp picked points, paired by name, or\n"
    "              vertex-index lists, paired by order); added to the pairs (implies features)\n"
    "  --epsilon-deg  freedom of every edge's arc in the feature optimisation (default 0.5)\n"
    "  --feature-solver  optimiser of the feature map: barrier (default, the tailored log-barrier\n"
    "              Newton method) or ipopt (the reference; much slower on large models)\n"
    "  --path      how the in-betweens move: rigid (default; every part turns and stretches as\n"
    "              rigidly as it can, as-rigid-as-possible interpolation) or linear (every vertex\n"
    "              on a straight line, the thesis)\n"
    "  --cache     reuse / store sphere maps in DIR\n"
    "  --json      write the report (merged_vertices, merged_faces, intersections, timings,\n"
    "              spheremap_a, spheremap_b, b_transform, map_distortion, path, path_stats,\n"
    "              frames_quality, a_vertex_to_merged, b_vertex_to_merged)\n"
    "Exit codes: 0 ok, 1 usage, 2 bad input, 3 computation failed, 4 cancelled.\n";

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

core::Json intArray(const std::vector<int>& v) {
  core::Json a = core::Json::array();
  for (int x : v) a.push(x);
  return a;
}

} // namespace

int runMorph(const std::vector<std::string>& argvIn) {
  // "--landmarks A_FILE B_FILE" takes two values; take it out before the generic parser.
  std::vector<std::string> argv;
  std::vector<std::string> landmarks;
  for (std::size_t i = 0; i < argvIn.size(); ++i) {
    if (argvIn[i] != "--landmarks") {
      argv.push_back(argvIn[i]);
      continue;
    }
    if (i + 2 >= argvIn.size()) {
      return usageError("morph", "--landmarks needs two files (A's and B's)", kHelp);
    }
    landmarks = {argvIn[i + 1], argvIn[i + 2]};
    i += 2;
  }
  int exitCode = kOk;
  const std::optional<Args> parsed = parseCommand("morph", kHelp, argv, std::set<std::string>{},
                   std::set<std::string>{"--frames", "--out", "--format", "--features", "--json", "--cache",
                                         "--epsilon-deg", "--feature-solver", "--path"}, exitCode);
  if (!parsed) return exitCode;
  const Args& args = *parsed;
  auto usage = [&](const std::string& why) { return usageError("morph", why, kHelp); };
  if (args.positional().size() != 2) return usage("expected two models A and B");
  if (!args.value("--out")) return usage("--out DIR is required");
  if (!args.value("--frames")) return usage("--frames N is required");
  int frames = 0;
  try {
    const double n = args.number("--frames", 0);
    if (n != static_cast<int>(n) || n < 2) return usage("--frames must be a whole number >= 2");
    frames = static_cast<int>(n);
  } catch (const UsageError& e) {
    return usage(e.what());
  }
  const std::string format = args.value("--format").value_or("obj");
  if (format != "obj" && format != "ply" && format != "gltf") return usage("unknown --format '" + format + "' (obj, ply or gltf)");
  const std::string features = args.value("--features").value_or(landmarks.empty() ? "none" : "pairs");
  const bool useFeatures = features != "none" || !landmarks.empty();
  double epsilonDeg = 0.5;
  try {
    epsilonDeg = args.number("--epsilon-deg", 0.5);
  } catch (const UsageError& e) {
    return usage(e.what());
  }
  if (!(epsilonDeg > 0 && epsilonDeg <= 90)) return usage("--epsilon-deg must be in (0, 90]");
  core::FeatureMapSolver featureSolver = core::FeatureMapSolver::Barrier;
  if (auto v = args.value("--feature-solver"); v && !core::parseFeatureMapSolver(*v, featureSolver))
    return usage("unknown --feature-solver '" + *v + "' (barrier or ipopt)");
  core::PathMethod pathMethod = core::PathMethod::Rigid;
  if (auto v = args.value("--path"); v && !core::parsePathMethod(*v, pathMethod))
    return usage("unknown --path '" + *v + "' (rigid or linear)");
  const std::string outDir = *args.value("--out");
  const std::string pathA = args.positional()[0], pathB = args.positional()[1];

  core::Json report = core::Json::object();
  report.set("a", pathA).set("b", pathB).set("frames", frames).set("format", format).set("features", features);
  report.set("path", core::pathMethodName(pathMethod));
  core::Json timings = core::Json::object();
  auto finish = [&](int code, const std::string& message) {
    report.set("status", core::statusName(static_cast<core::Status>(code))).set("message", message);
    report.set("timings", timings);
    if (code != kOk) std::fprintf(stderr, "%s\n", message.c_str());
    if (auto j = args.value("--json")) {
      try {
        core::writeFileAtomically(*j, report.dump());
      } catch (const core::Error& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return code == kOk ? static_cast<int>(kFailed) : code;
      }
    }
    return code;
  };

  // From here on Ctrl-C cancels: a signal during the (uninterruptible) loading stops the first stage.
  TerminalProgress progress;

  // Load and validate both models.
  auto t = Clock::now();
  core::Mesh a, b;
  try {
    a = core::loadMesh(pathA).mesh;
    b = core::loadMesh(pathB).mesh;
  } catch (const core::Error& e) {
    return finish(static_cast<int>(e.status()), e.what());
  }
  timings.set("load", since(t));
  for (const core::Mesh* m : {&a, &b}) {
    const std::string problem = core::morphabilityProblem(core::validateMesh(*m));
    if (!problem.empty())
      return finish(kBadInput, m->name + ": " + problem + " (try 'spheremorph-cli info --repair')");
  }

  const double sphereStart = useFeatures ? 0.2 : 0.0, sphereEnd = useFeatures ? 0.6 : 0.8;

  // Features (thesis chapter 3, Algorithm 4): align B to A and pair feature points.
  core::FeatureCorrespondenceOptions featureOptions;
  featureOptions.epsilonDeg = epsilonDeg;
  featureOptions.map.solver = featureSolver;
  core::FeatureCorrespondenceResult correspondence;
  if (useFeatures) {
    try {
      if (features != "auto" && features != "pairs")
        featureOptions.manualPairs = core::readPairsCsv(features, a.vertexCount(), b.vertexCount());
      if (!landmarks.empty()) {
        const core::FeaturePairs fromLandmarks = core::importLandmarks(landmarks[0], a, landmarks[1], b);
        featureOptions.manualPairs.pairs.insert(featureOptions.manualPairs.pairs.end(), fromLandmarks.pairs.begin(),
                                                fromLandmarks.pairs.end());
      }
    } catch (const core::Error& e) {
      return finish(static_cast<int>(e.status()), e.what());
    }
    featureOptions.autoPairs = features == "auto";
    t = Clock::now();
    core::SubProgress featureProgress(progress, 0.0, sphereStart);
    correspondence = core::computeFeatureCorrespondence(a, b, featureOptions, featureProgress);
    timings.set("features", since(t));
    if (correspondence.status != core::Status::Ok)
      return finish(static_cast<int>(correspondence.status), "features: " + correspondence.message);
    report.set("features_report", correspondence.report);
    b = core::transformedMesh(b, correspondence.bTransform);
  }

  // Sphere maps (thesis §2.2).
  core::SphereMapOptions sphereOptions;
  if (auto c = args.value("--cache")) sphereOptions.cacheDir = *c;
  core::SphereMapResult maps[2];
  double mapSeconds[2] = {0, 0};
  {
    // The two maps are independent: they are computed at once, on two threads.
    core::SubProgress sub(progress, sphereStart, sphereEnd);
    core::ParallelProgress both(sub, 2);
    // An exception in either map reaches the command's handler after both have stopped.
    core::parallelFor(2, 2, [&](int i, int) {
      const auto start = Clock::now();
      maps[i] = core::computeSphereMap(i ? b : a, sphereOptions, both.child(i));
      mapSeconds[i] = since(start);
    });
  }
  const char* keys[2] = {"spheremap_a", "spheremap_b"};
  for (int i = 0; i < 2; ++i) {
    timings.set(keys[i], mapSeconds[i]);
    report.set(keys[i], core::sphereMapReportJson(maps[i], i ? b : a));
  }
  for (int i = 0; i < 2; ++i)
    if (maps[i].status != core::Status::Ok)
      return finish(static_cast<int>(maps[i].status), (i ? b : a).name + ": " + maps[i].message);

  // Feature-constrained map of B (thesis §3.2.4).
  if (useFeatures) {
    t = Clock::now();
    core::SubProgress mapProgress(progress, sphereEnd, 0.8);
    const core::FeatureMapResult fm = core::computeFeatureCorrespondenceMap(b.F, maps[0].sphere, maps[1].sphere,
                                                                           correspondence.pairs, featureOptions, mapProgress);
    timings.set("feature_map", since(t));
    report.set("feature_map", core::featureMapReportJson(fm, correspondence.pairs, epsilonDeg));
    if (fm.status != core::Status::Ok) return finish(static_cast<int>(fm.status), "feature optimisation: " + fm.message);
    maps[1].sphere = fm.sphere;
    if (!fm.unreachable.empty())
      std::fprintf(stderr, "%s: %zu manual pair(s) stay farther than 0.5 degrees apart on the sphere; a larger "
                   "--epsilon-deg lets the map bend more\n", b.name.c_str(), fm.unreachable.size());
  }

  // Merged topology (thesis §2.3).
  t = Clock::now();
  core::SubProgress mergeProgress(progress, 0.8, 0.9);
  const core::MergeResult merged = core::mergeSphereMaps(a, maps[0].sphere, b, maps[1].sphere, {}, mergeProgress);
  timings.set("merge", since(t));
  if (merged.status != core::Status::Ok) return finish(static_cast<int>(merged.status), merged.message);
  const core::MergedMesh& m = merged.merged;
  const core::MergeStats& s = merged.stats;
  report.set("merged_vertices", m.vertexCount())
      .set("merged_faces", m.faceCount())
      .set("intersections", m.intersections)
      .set("shared_vertices", s.sharedVertices)
      .set("a_vertices_on_b_edges", s.aVerticesOnBEdges)
      .set("b_vertices_on_a_edges", s.bVerticesOnAEdges)
      .set("shared_edge_pieces", s.sharedEdgePieces)
      .set("sphere_degenerate_faces", s.sphereDegenerateFaces);
  core::Json transform = core::Json::array();
  for (int r = 0; r < 4; ++r) {
    core::Json rowJ = core::Json::array();
    for (int c = 0; c < 4; ++c) rowJ.push(correspondence.bTransform(r, c));
    transform.push(rowJ);
  }
  report.set("b_transform", transform);

  const core::MapDistortion distortion = core::measureMapDistortion(m.VA, m.VB, m.F);
  report.set("map_distortion", core::Json::object()
                                   .set("mean", distortion.mean)
                                   .set("p50", distortion.p50)
                                   .set("p95", distortion.p95)
                                   .set("p99", distortion.p99)
                                   .set("area_over_10", distortion.areaOver10));

  // Morph path.
  std::shared_ptr<const core::MorphPath> morphPath;
  if (pathMethod == core::PathMethod::Rigid) {
    t = Clock::now();
    core::SubProgress pathProgress(progress, 0.9, 0.92);
    const core::MorphPathResult built = core::buildMorphPath(m, {}, pathProgress);
    timings.set("path_setup", since(t));
    if (built.status != core::Status::Ok) return finish(static_cast<int>(built.status), built.message);
    morphPath = built.path;
    report.set("path_stats", core::Json::object()
                                 .set("rigid_faces", built.stats.rigidFaces)
                                 .set("following_faces", built.stats.followingFaces)
                                 .set("max_turn_deg", built.stats.maxTurnDeg)
                                 .set("condition_estimate", built.stats.conditionEstimate)
                                 .set("end_residual", built.stats.endResidual)
                                 .set("rotation_seconds", built.stats.rotationSeconds)
                                 .set("factor_seconds", built.stats.factorSeconds)
                                 .set("check_seconds", built.stats.checkSeconds));
  }

  // Export.
  t = Clock::now();
  core::FrameExportResult written;
  core::Json files = core::Json::array();
  try {
    if (format == "gltf") {
      std::filesystem::create_directories(outDir);
      const std::string path = (std::filesystem::path(outDir) / "morph.gltf").string();
      written = core::writeGltfMorph(m, path, progress, morphPath.get());
      report.set("gltf_key_frames", static_cast<int>(written.quality.size()))
          .set("gltf_key_deviation", written.keyDeviation);
    } else {
      core::SubProgress exportProgress(progress, 0.9, 1.0);
      written = core::writeMeshFrames(m, frames, outDir, format == "ply" ? core::FrameFormat::Ply : core::FrameFormat::Obj,
                                      exportProgress, morphPath.get());
      if (written.status == core::Status::Cancelled) return finish(kCancelled, "cancelled while writing frames");
    }
  } catch (const std::filesystem::filesystem_error& e) {
    return finish(kFailed, std::string("cannot create ") + outDir + ": " + e.what());
  } catch (const core::Error& e) {
    return finish(static_cast<int>(e.status()), e.what());
  }
  for (const auto& f : written.files) files.push(f);
  timings.set("export", since(t));
  timings.set("path_frames", written.pathSeconds);
  core::Json quality = core::Json::array();
  for (const core::FrameQuality& q : written.quality)
    quality.push(core::Json::object()
                     .set("t", q.t)
                     .set("flipped", q.flipped)
                     .set("collapsed", q.collapsed)
                     .set("volume_ratio", q.volumeRatio)
                     .set("edge_stretch_p99", q.edgeStretchP99));
  report.set("frames_quality", quality);
  report.set("files", files);
  report.set("a_vertex_to_merged", intArray(m.aVertexToMerged));
  report.set("b_vertex_to_merged", intArray(m.bVertexToMerged));
  progress.clear();
  double worstFlipped = 0;
  for (const core::FrameQuality& q : written.quality) worstFlipped = std::max(worstFlipped, q.flipped);
  std::printf("%s + %s: %d merged vertices, %d merged faces, %d intersections; map distortion %.2f (mean); "
              "%s path, at most %.2f %% of faces flipped in a frame; wrote %zu file(s) to %s\n",
              a.name.c_str(), b.name.c_str(), m.vertexCount(), m.faceCount(), m.intersections, distortion.mean,
              core::pathMethodName(pathMethod), 100.0 * worstFlipped, files.asArray().size(), outDir.c_str());
  return finish(kOk, "ok");
}

} // namespace spheremorph::cli
