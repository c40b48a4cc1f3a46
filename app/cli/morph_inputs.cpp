#include "app/cli/morph_inputs.h"

#include "core/features/feature_pairs.h"
#include "core/mesh/repair.h"

#include <cstdio>

namespace spheremorph::cli {

namespace {

// With --repair: each model repaired (core::repairMesh, the code behind 'info --repair' and the
// window's Repair button), every change printed and listed in report["repairs"]["a" / "b"].
void repairModels(const MorphRequest& request, core::PipelineInputs& in, core::Json& report) {
  core::RepairOptions options;
  options.keepLargestComponent = request.keepLargest;
  core::Json repairs = core::Json::object();
  for (int i = 0; i < 2; ++i) {
    const core::Mesh& mesh = *in.models[i].mesh;
    core::RepairResult repaired = core::repairMesh(mesh, options);
    for (const std::string& change : repaired.repairs) std::printf("%s: repaired: %s\n", mesh.name.c_str(), change.c_str());
    repairs[i ? "b" : "a"] = repaired.repairs;
    if (!repaired.repairs.empty()) {
      repaired.mesh.name = mesh.name;
      in.models[i] = core::pipelineModel(std::make_shared<const core::Mesh>(std::move(repaired.mesh)));
    }
  }
  report["repairs"] = repairs;
}

// What to try for one model that failed validation (with its report): --repair, or the repair's
// own advice ("" when there is none after --repair).
std::string repairHint(const MorphRequest& request, const core::ValidationReport& report) {
  core::RepairOptions used;
  used.keepLargestComponent = request.keepLargest;
  if (!request.repair) {
    // A model only another model helps (a torus, invalid numbers) gets that advice, not --repair.
    if (!core::repairMayHelp(report))
      if (const core::RepairAdvice advice = core::repairAdvice(report, {}); !advice.text.empty()) return " (" + advice.text + ")";
    return " (try --repair)";
  }
  const core::RepairAdvice advice = core::repairAdvice(report, used);
  return advice.text.empty() ? "" : " (" + advice.text + (advice.keepLargest ? ": --keep-largest" : "") + ")";
}

} // namespace

core::PipelineInputs readInputs(const MorphRequest& request, core::Json& report) {
  core::PipelineInputs in;
  in.options = request.options;
  in.models[0] = core::loadPipelineModel(request.pathA);
  in.models[1] = core::loadPipelineModel(request.pathB);
  if (request.repair) repairModels(request, in, report);
  const core::Mesh &a = *in.models[0].mesh, &b = *in.models[1].mesh;
  if (!request.pairsFile.empty()) {
    in.givenPairs = core::readPairsCsv(request.pairsFile, a.vertexCount(), b.vertexCount());
    if (in.givenPairs.pairs.empty())
      std::fprintf(stderr, "%s: the file lists no pairs; the morph uses none\n", request.pairsFile.c_str());
  }
  if (!request.landmarks.empty()) {
    const core::FeaturePairs given = core::importLandmarks(request.landmarks[0], a, request.landmarks[1], b);
    in.givenPairs.pairs.insert(in.givenPairs.pairs.end(), given.pairs.begin(), given.pairs.end());
  }
  return in;
}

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

void warnUncertainAlignment(core::Pipeline& pipeline) {
  const auto c = pipeline.store()->find<core::FeatureCorrespondenceResult>(core::StageId::Correspondence,
                                                                           pipeline.keys().correspondence);
  if (c && c->alignment.chosenByGuide) {
    std::fprintf(stderr, "%s: B's pose follows the pairs; the surfaces alone fit best with B turned %.0f degrees\n",
                 pipeline.inputs().models[1].mesh->name.c_str(), c->alignment.guideTurnDeg);
    return;
  }
  if (!c || !c->alignment.ambiguous) return;
  std::fprintf(stderr, "%s: the alignment is uncertain: B turned %.0f degrees fits the surface almost as well "
               "(%.1f %% apart); if the morph turns B round, give a few pairs (--landmarks or PAIRS.csv)\n",
               pipeline.inputs().models[1].mesh->name.c_str(), c->alignment.runnerUpTurnDeg,
               100 * (c->alignment.runnerUpScore / c->alignment.score - 1));
}

std::string invalidModelsMessage(const MorphRequest& request, core::Pipeline& pipeline) {
  std::string message;
  for (int i = 0; i < 2; ++i)
    if (const auto v = pipeline.validation(i); v->status != core::Status::Ok)
      message += (message.empty() ? "" : "\n") + v->message + repairHint(request, v->report);
  return message;
}

} // namespace spheremorph::cli
