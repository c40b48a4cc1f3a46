// `spheremorph-cli morph`: a thin driver of core/pipeline (thesis §2.3 and chapter 3): load both
// models, read the given pairs, run the pipeline through the merge, export, and report.
#include "app/cli/commands.h"
#include "app/cli/morph_args.h"
#include "app/cli/terminal_progress.h"

#include "core/common/json.h"
#include "core/common/memory.h"
#include "core/features/feature_pairs.h"
#include "core/io/save_mesh.h"
#include "core/mesh/repair.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/pipeline_report.h"

#include <chrono>
#include <cstdio>
#include <new>

namespace spheremorph::cli {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// With --repair: each model repaired (core::repairMesh, the code behind 'info --repair' and the
// window's Repair button), every change printed and listed in report["repairs"]["a" / "b"].
void repairModels(const MorphRequest& request, core::PipelineInputs& in, core::Json& report) {
  core::RepairOptions options;
  options.keepLargestComponent = request.keepLargest;
  core::Json repairs = core::Json::object();
  for (int i = 0; i < 2; ++i) {
    const core::Mesh& mesh = *in.models[i].mesh;
    core::RepairResult repaired = core::repairMesh(mesh, options);
    core::Json log = core::Json::array();
    for (const std::string& change : repaired.repairs) {
      std::printf("%s: repaired: %s\n", mesh.name.c_str(), change.c_str());
      log.push(change);
    }
    repairs.set(i ? "b" : "a", log);
    if (!repaired.repairs.empty()) {
      repaired.mesh.name = mesh.name;
      in.models[i] = core::pipelineModel(std::make_shared<const core::Mesh>(std::move(repaired.mesh)));
    }
  }
  report.set("repairs", repairs);
}

// The pipeline's inputs: both models (repaired with --repair) and the pairs given by file.
// Throws core::Error (I/O).
core::PipelineInputs readInputs(const MorphRequest& request, core::Json& report) {
  core::PipelineInputs in;
  in.options = request.options;
  in.models[0] = core::loadPipelineModel(request.pathA);
  in.models[1] = core::loadPipelineModel(request.pathB);
  if (request.repair) repairModels(request, in, report);
  const core::Mesh &a = *in.models[0].mesh, &b = *in.models[1].mesh;
  if (!request.pairsFile.empty()) in.givenPairs = core::readPairsCsv(request.pairsFile, a.vertexCount(), b.vertexCount());
  if (!request.landmarks.empty()) {
    const core::FeaturePairs given = core::importLandmarks(request.landmarks[0], a, request.landmarks[1], b);
    in.givenPairs.pairs.insert(in.givenPairs.pairs.end(), given.pairs.begin(), given.pairs.end());
  }
  return in;
}

// Tells the user which given pairs the feature map could not bring together.
void warnUnreachable(core::Pipeline& pipeline) {
  const auto inter = pipeline.store()->find<core::InterSurfaceMapResult>(core::StageId::InterSurfaceMap,
                                                                          pipeline.keys().interSurface);
  if (inter && inter->lowDistortionUsed)
    for (const core::UnmetPair& u : inter->lowDistortion.unmet) {
      const core::FeaturePair& p = inter->pairs.pairs[u.index];
      std::fprintf(stderr, "pair %d (A %d, B %d%s%s) is not exact: %.3g degrees apart; %s\n", u.index + 1, p.a, p.b,
                   p.name.empty() ? "" : ", ", p.name.c_str(), u.angleDeg, u.reason.c_str());
    }
  if (!inter || !inter->featureMapUsed || inter->featureMap.unreachable.empty()) return;
  std::fprintf(stderr, "%s: %zu manual pair(s) stay farther than %g degrees apart on the sphere; a larger "
               "--epsilon-deg lets the map bend more\n", pipeline.inputs().models[1].mesh->name.c_str(),
               inter->featureMap.unreachable.size(), core::featureOptions(pipeline.inputs().options).map.reachDeg);
}

// What to try after a model failed validation: --repair, or the repair's own advice after it.
std::string repairHint(const MorphRequest& request, core::Pipeline& pipeline) {
  if (!request.repair) return " (try --repair)";
  core::RepairOptions used;
  used.keepLargestComponent = request.keepLargest;
  for (int i = 0; i < 2; ++i)
    if (const auto v = pipeline.validation(i); v->status != core::Status::Ok)
      if (const core::RepairAdvice advice = core::repairAdvice(v->report, used); !advice.text.empty()) return " (" + advice.text + ")";
  return "";
}

} // namespace

int runMorph(const std::vector<std::string>& argv) {
  int exitCode = kOk;
  const std::optional<MorphRequest> request = parseMorphRequest(argv, exitCode);
  if (!request) return exitCode;
  core::Json report = core::Json::object();
  report.set("a", request->pathA).set("b", request->pathB).set("frames", request->output.frames);
  report.set("format", request->output.format).set("features", request->features);
  core::Json timings = core::Json::object();
  auto finish = [&](core::Status status, const std::string& message) {
    report.set("status", core::statusName(status)).set("message", message).set("timings", timings);
    if (status != core::Status::Ok) std::fprintf(stderr, "%s\n", message.c_str());
    try {
      if (request->json) core::writeFileAtomically(*request->json, report.dump());
    } catch (const core::Error& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return status == core::Status::Ok ? static_cast<int>(kFailed) : static_cast<int>(status);
    }
    return static_cast<int>(status);
  };

  // From here on Ctrl-C cancels: a signal during the (uninterruptible) loading stops the first stage.
  TerminalProgress progress;
  auto t = Clock::now();
  core::PipelineInputs inputs;
  try {
    inputs = readInputs(*request, report);
  } catch (const core::Error& e) {
    return finish(e.status(), e.what());
  } catch (const std::bad_alloc&) {
    markOutOfMemory();
    return finish(core::Status::Failed, core::outOfMemoryMessage("loading the models"));
  }
  timings.set("load", since(t));
  const double loadPeak = core::peakResidentMegabytes();

  core::Pipeline pipeline(std::move(inputs), std::make_shared<core::PipelineStore>(request->cacheDir));
  core::SubProgress computeProgress(progress, 0.0, 0.9);
  const core::PipelineOutcome outcome = pipeline.run(core::StageId::MorphPath, computeProgress);
  for (const auto& [name, seconds] : pipeline.timings()) timings.set(name, seconds);
  core::Json memory = core::Json::object().set("load", loadPeak);
  for (const auto& [name, mb] : pipeline.peakMemory()) memory.set(name, mb);
  core::addPipelineReport(report, pipeline);
  warnUnreachable(pipeline);
  if (outcome.outOfMemory) markOutOfMemory();
  if (outcome.status != core::Status::Ok) {
    const bool invalid = outcome.stage == core::StageId::Validate && outcome.status == core::Status::BadInput;
    return finish(outcome.status, outcome.message + (invalid ? repairHint(*request, pipeline) : std::string()));
  }

  const core::MergedMesh& merged = pipeline.merge(progress)->merged;
  const auto path = pipeline.morphPath(progress);
  t = Clock::now();
  core::SubProgress exportProgress(progress, 0.9, 1.0);
  const core::ExportResult written =
      core::exportMorph(merged, request->output, exportProgress, path ? path->path.get() : nullptr);
  if (written.status != core::Status::Ok) {
    if (written.outOfMemory) markOutOfMemory();
    return finish(written.status, written.message);
  }
  timings.set("export", since(t)).set("path_frames", written.pathSeconds);
  report.set("peak_memory_mb", memory.set("export", core::peakResidentMegabytes()));
  core::addExportReport(report, written);
  core::Json files = core::Json::array();
  for (const auto& f : written.files) files.push(f);
  report.set("files", files);
  progress.clear();
  std::printf("%s + %s: %d merged vertices, %d merged faces, %d intersections; map distortion %.2f (mean); "
              "%s path; wrote %zu file(s) to %s\n", pipeline.inputs().models[0].mesh->name.c_str(),
              pipeline.inputs().models[1].mesh->name.c_str(), merged.vertexCount(), merged.faceCount(),
              merged.intersections, report.at("map_distortion").at("mean").asNumber(),
              core::pathMethodName(pipeline.inputs().options.path), written.files.size(), request->output.dir.c_str());
  return finish(core::Status::Ok, "ok");
}

} // namespace spheremorph::cli
