// `spheremorph-cli morph`: a thin driver of core/pipeline (thesis §2.3 and chapter 3): load both
// models, read the given pairs, run the pipeline through the merge, export, and report.
#include "app/cli/commands.h"
#include "app/cli/morph_args.h"
#include "app/cli/morph_inputs.h"
#include "app/cli/terminal_progress.h"

#include "core/common/json.h"
#include "core/common/memory.h"
#include "core/io/save_mesh.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/pipeline_report.h"

#include <chrono>
#include <cstdio>
#include <new>

namespace spheremorph::cli {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// A note on the parts of A (each at least kNotableTurnedArea of its area) that turn more than half a turn on
// the rigid path: their in-betweens face away from both ends (METRICS.md counts them as flipped).
void printTurnedParts(const core::MorphPathStats& stats) {
  for (const core::TurnedPatch& p : stats.turnedPatches) {
    if (p.area < core::kNotableTurnedArea) break;  // largest first
    std::printf("note: %.1f %% of A's area around (%.3f, %.3f, %.3f) turns up to %.0f degrees on the way "
                "(the poses differ that much there, or the map twists the part): its in-betweens face away "
                "from both ends\n",
                100 * p.area, p.centroidA.x(), p.centroidA.y(), p.centroidA.z(), p.maxTurnDeg);
  }
}

} // namespace

int runMorph(const std::vector<std::string>& argv) {
  int exitCode = kOk;
  const std::optional<MorphRequest> request = parseMorphRequest(argv, exitCode);
  if (!request) return exitCode;
  core::Json report = {{"a", request->pathA},
                       {"b", request->pathB},
                       {"frames", request->output.frames},
                       {"format", request->output.format},
                       {"features", request->features}};
  core::Json timings = core::Json::object();
  auto finish = [&](core::Status status, const std::string& message) {
    report["status"] = core::statusName(status);
    report["message"] = message;
    report["timings"] = timings;
    if (status != core::Status::Ok) std::fprintf(stderr, "%s\n", message.c_str());
    try {
      if (request->json) core::writeFileAtomically(*request->json, core::jsonText(report));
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
  timings["load"] = since(t);
  const double loadPeak = core::peakResidentMegabytes();

  core::Pipeline pipeline(std::move(inputs), std::make_shared<core::PipelineStore>(request->cacheDir));
  core::SubProgress computeProgress(progress, 0.0, 0.9);
  const core::PipelineOutcome outcome = pipeline.run(core::StageId::MorphPath, computeProgress);
  for (const auto& [name, seconds] : pipeline.timings()) timings[name] = seconds;
  core::Json memory = {{"load", loadPeak}};
  for (const auto& [name, mb] : pipeline.peakMemory()) memory[name] = mb;
  core::addPipelineReport(report, pipeline);
  warnUnreachable(pipeline);
  warnUncertainAlignment(pipeline);
  if (outcome.outOfMemory) markOutOfMemory();
  if (outcome.status != core::Status::Ok) {
    const bool invalid = outcome.stage == core::StageId::Validate && outcome.status == core::Status::BadInput;
    return finish(outcome.status, invalid ? invalidModelsMessage(*request, pipeline) : outcome.message);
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
  timings["export"] = since(t);
  timings["path_frames"] = written.pathSeconds;
  memory["export"] = core::peakResidentMegabytes();
  report["peak_memory_mb"] = memory;
  core::addExportReport(report, written);
  report["files"] = written.files;
  progress.clear();
  std::printf("%s + %s: %d merged vertices, %d merged faces, %d intersections; map distortion %.2f (mean); "
              "%s path; wrote %zu file(s) to %s\n", pipeline.inputs().models[0].mesh->name.c_str(),
              pipeline.inputs().models[1].mesh->name.c_str(), merged.vertexCount(), merged.faceCount(),
              merged.intersections, report.at("map_distortion").at("mean").get<double>(),
              core::pathMethodName(pipeline.inputs().options.path), written.files.size(), request->output.dir.c_str());
  if (pipeline.interSurfaceMap(progress)->byIndex)
    std::printf("note: A and B have the same faces: vertex i of A morphs into vertex i of B "
                "(--same-mesh map maps them as two different models)\n");
  if (path) printTurnedParts(path->stats);
  return finish(core::Status::Ok, "ok");
}

} // namespace spheremorph::cli
