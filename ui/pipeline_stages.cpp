// The pipeline stages after loading, run by PipelineController through core::Pipeline on its one
// store: sphere maps (A and B at once on two threads when both are due), the feature
// correspondence, the inter-surface (feature-constrained) map of B, the merge and the morph's GPU
// data. Which stage runs next, and whether a result is current, follows from the stage keys.
#include "core/common/parallel_for.h"
#include "core/common/parallel_progress.h"
#include "core/merge/sphere_predicates.h"
#include "ui/morph_builder.h"
#include "ui/pipeline_controller.h"

#include <algorithm>
#include <exception>

namespace spheremorph::ui {

namespace {

[[noreturn]] void throwCancelled() { throw core::Error(core::Status::Cancelled, "cancelled"); }

// Turns a stage's status into an exception the worker reports (or a cancel).
void check(core::Status status, const std::string& message, const std::string& name) {
  if (status == core::Status::Cancelled) throwCancelled();
  if (status != core::Status::Ok) throw core::Error(status, name.empty() ? message : name + ": " + message);
}

// A sphere map (of `model` in `slot`, moved by `transform`) with the exact orientation of every
// face and the surface the sphere views draw.
std::shared_ptr<SphereState> sphereState(const core::SphereMapResult& map, const core::Mesh& model, int slot,
                                         const Eigen::Matrix4d& transform) {
  auto state = std::make_shared<SphereState>();
  state->transform = transform;
  state->map = map;
  check(state->map.status, state->map.message, model.name);
  const auto& X = state->map.sphere;
  const auto& F = model.F;
  state->orientation.resize(static_cast<std::size_t>(F.rows()));
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = X.row(F(f, 0)).transpose(), b = X.row(F(f, 1)).transpose(), c = X.row(F(f, 2)).transpose();
    const int o = core::sphereOrientation(a, b, c);
    state->orientation[static_cast<std::size_t>(f)] = static_cast<signed char>(o);
    if (o < 0) ++state->flipped;
  }
  std::vector<QColor> colors(state->orientation.size(), modelColor(slot));
  for (std::size_t f = 0; f < colors.size(); ++f)
    if (state->orientation[f] <= 0) colors[f] = QColor(230, 30, 30);  // flipped or degenerate
  state->surface = std::make_shared<const SurfaceData>(surfaceWithFaceColors(X, F, colors));
  return state;
}

// True when `e` holds a cancellation (a core::Error with status Cancelled).
bool isCancel(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const core::Error& error) {
    return error.status() == core::Status::Cancelled;
  } catch (...) {
    return false;
  }
}

// The message of the exception in `e`.
std::string messageOf(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& error) {
    return error.what();
  } catch (...) {
    return "unknown error";
  }
}

} // namespace

PipelineController::Plan PipelineController::plan() const {
  Plan p;
  for (int i = 0; i < 2; ++i) p.inputs.models[i] = pipelineModels_[i];
  p.inputs.options = options_;
  p.features = options_.features && ready(0) && ready(1);
  p.inputs.options.features = p.features;
  if (p.features && pairsEdited_ && pairs_) p.inputs.editedPairs = *pairs_;
  p.keys = core::stageKeys(p.inputs);
  // A failed correspondence leaves B in its own frame, a failed feature map B's own map.
  if (p.features && failedFor(Stage::Correspondence, p.keys.correspondence)) {
    p.features = false;
    p.inputs.options.features = false;
    p.inputs.editedPairs.reset();
    p.keys = core::stageKeys(p.inputs);
  }
  if (failedFor(Stage::FeatureMap, p.keys.interSurface)) {
    p.inputs.editedPairs = core::FeaturePairs{};
    p.keys = core::stageKeys(p.inputs);
  }
  return p;
}

core::StageKey PipelineController::keyOf(const Plan& plan, Stage stage) {
  switch (stage) {
  case Stage::SphereA: return plan.keys.sphere[0];
  case Stage::SphereB: return plan.keys.sphere[1];
  case Stage::Correspondence: return plan.keys.correspondence;
  case Stage::FeatureMap: return plan.keys.interSurface;
  case Stage::Merge:
  case Stage::Morph: return plan.keys.morphPath ? plan.keys.morphPath : plan.keys.merge;
  default: break;  // jobs without a result of their own
  }
  return 0;
}

bool PipelineController::failedFor(Stage stage, core::StageKey key) const { return failed_.count({stage, key}) > 0; }

bool PipelineController::isCurrent(Stage stage) const {
  auto held = heldKey_.find(stage);
  if (held == heldKey_.end()) return false;
  if (stage != Stage::Correspondence) return held->second == keyOf(plan(), stage);
  // The correspondence as asked for (a failed one is current too: it is not retried).
  core::PipelineInputs asked;
  for (int i = 0; i < 2; ++i) asked.models[i] = pipelineModels_[i];
  asked.options = options_;
  asked.options.features = options_.features && ready(0) && ready(1);
  return asked.options.features && held->second == core::stageKeys(asked).correspondence;
}

bool PipelineController::pending(const Plan& plan, Stage stage) const {
  const core::StageKey key = keyOf(plan, stage);
  auto held = heldKey_.find(stage);
  return !(held != heldKey_.end() && held->second == key) && !failedFor(stage, key);
}

bool PipelineController::hold(Stage stage, core::StageKey key) {
  const Plan p = plan();
  if (keyOf(p, stage) != key) return false;  // the inputs changed while it ran: not shown as current
  heldKey_[stage] = key;
  return true;
}

void PipelineController::enqueueStage(std::vector<KeyedStage> stages, Stage id, Work work) {
  queue_.push_back(Job{id, stageTitle(id), std::move(work), -1, std::move(stages)});
  startNext();
}

void PipelineController::enqueuePipeline(const Plan& plan, std::vector<KeyedStage> stages, Stage id, PipelineWork work) {
  enqueueStage(std::move(stages), id, [inputs = plan.inputs, store = store_, work = std::move(work)](core::Progress& progress) {
    core::Pipeline pipeline(inputs, store);
    return work(pipeline, progress);
  });
}

void PipelineController::setAutoRun(bool on) {
  autoRun_ = on;
  schedule();
}

void PipelineController::resume() {
  paused_ = false;
  schedule();
}

void PipelineController::setPairs(const core::FeaturePairs& pairs) {
  pairs_ = std::make_shared<const core::FeaturePairs>(pairs);
  pairsEdited_ = true;
  paused_ = false;
  emit resultsChanged(Stage::Correspondence);
  schedule();
}

void PipelineController::setOptions(const PipelineOptions& options) {
  if (options_.autoPairs != options.autoPairs) pairsEdited_ = false;
  options_ = options;
  paused_ = false;
  schedule();
}

bool PipelineController::ready(int slot) const { return models_[slot] && morphable(models_[slot]->report); }

void PipelineController::schedule() {
  if (!autoRun_ || paused_ || running_ || !queue_.empty()) return;
  const Plan p = plan();
  // With features on, B is mapped after the correspondence has aligned it to A (Algorithm 4). A's
  // map waits for it too, so that both maps run together once B's frame is known. A morph by index
  // needs no correspondence: it then runs after the morph, for the feature views.
  const bool byIndex = core::morphsByIndex(p.inputs);
  if (p.features && !byIndex && pending(p, Stage::Correspondence)) return runCorrespondence(p);
  const bool both = ready(0) && ready(1);
  // Both maps at once when both are due; else the one that is (B missing, mapped or failed).
  if (both && pending(p, Stage::SphereA) && pending(p, Stage::SphereB)) return runSpheres(p);
  if (ready(0) && pending(p, Stage::SphereA)) return runSphere(p, 0);
  if (ready(1) && pending(p, Stage::SphereB)) return runSphere(p, 1);
  if (!both || !isCurrent(Stage::SphereA) || !isCurrent(Stage::SphereB)) return;
  // The pairs the feature map honours: with features, the edited ones or the correspondence's.
  const bool featureDue = p.features && p.inputs.editedPairs.value_or(pairs_ ? *pairs_ : core::FeaturePairs{}).enabledCount() > 0;
  if (featureDue && pending(p, Stage::FeatureMap)) return runFeatureMap(p);
  if (featureDue && !isCurrent(Stage::FeatureMap)) return;
  if (pending(p, Stage::Merge)) return runMerge(p);
  if (p.features && byIndex && pending(p, Stage::Correspondence)) runCorrespondence(p);
}

void PipelineController::runSphere(const Plan& plan, int slot) {
  const Stage stage = slot == 0 ? Stage::SphereA : Stage::SphereB;
  const core::StageKey key = keyOf(plan, stage);
  Plan alone = plan;
  if (!ready(1 - slot)) alone.inputs.models[1 - slot] = {};
  enqueuePipeline(alone, {{stage, key}}, stage, [this, slot, stage, key](core::Pipeline& pipeline, core::Progress& progress) -> Commit {
    const auto map = pipeline.sphereMap(slot, progress);
    if (progress.cancelled()) throwCancelled();
    const core::Mesh& mesh = slot == 0 ? *pipeline.inputs().models[0].mesh : *pipeline.alignedB(progress);
    auto state = sphereState(*map, mesh, slot, slot == 0 ? Eigen::Matrix4d::Identity() : pipeline.bTransform(core::nullProgress()));
    return [this, slot, stage, key, state] {
      if (!hold(stage, key)) return;
      spheres_[slot] = state;
      emit resultsChanged(stage);
    };
  });
}

void PipelineController::runSpheres(const Plan& plan) {
  const core::StageKey keys[2] = {plan.keys.sphere[0], plan.keys.sphere[1]};
  enqueuePipeline(plan, {{Stage::SphereA, keys[0]}, {Stage::SphereB, keys[1]}}, Stage::SphereMaps, [this, keys](core::Pipeline& pipeline, core::Progress& progress) -> Commit {
    const core::Mesh* meshes[2] = {pipeline.inputs().models[0].mesh.get(), pipeline.alignedB(progress).get()};
    const Eigen::Matrix4d transforms[2] = {Eigen::Matrix4d::Identity(), pipeline.bTransform(core::nullProgress())};
    // By index B's map is A's: computed once, here, and then found by both threads.
    if (pipeline.byIndex() && pipeline.sphereMap(0, progress)->status == core::Status::Cancelled) throwCancelled();
    // The two maps run at once, here and on a second thread (which inherits this worker's lower
    // priority); the parent sees the mean of their fractions and cancels both.
    core::ParallelProgress both(progress, 2);
    std::shared_ptr<const SphereState> states[2];
    std::exception_ptr thrown[2];  // looked at here, after the join
    core::parallelFor(2, 2, [&](int i, int) {
      try {
        states[i] = sphereState(*pipeline.sphereMap(i, both.child(i)), *meshes[i], i, transforms[i]);
      } catch (...) {
        thrown[i] = std::current_exception();
      }
    });
    if (progress.cancelled() || (thrown[0] && isCancel(thrown[0])) || (thrown[1] && isCancel(thrown[1]))) throwCancelled();
    const Stage stages[2] = {Stage::SphereA, Stage::SphereB};
    Commit commit = [this, keys, states, stages] {
      for (int i = 0; i < 2; ++i) {
        if (!states[i] || !hold(stages[i], keys[i])) continue;
        spheres_[i] = states[i];
        emit resultsChanged(stages[i]);
      }
    };
    std::string message;
    std::vector<Stage> failed;
    for (int i = 0; i < 2; ++i) {
      if (!thrown[i]) continue;
      // check() names the model; other exceptions (out of memory, ...) get its name here.
      std::string what = messageOf(thrown[i]);
      const std::string& name = meshes[i]->name;
      if (!name.empty() && what.rfind(name, 0) != 0) what = name + ": " + what;
      message += (message.empty() ? "" : "; ") + what;
      failed.push_back(stages[i]);
    }
    if (!failed.empty()) throw PartialFailure(message, std::move(commit), std::move(failed));
    return commit;
  });
}

void PipelineController::runCorrespondence(const Plan& plan) {
  const core::StageKey key = plan.keys.correspondence;
  enqueuePipeline(plan, {{Stage::Correspondence, key}}, Stage::Correspondence, [this, key](core::Pipeline& pipeline, core::Progress& progress) -> Commit {
    const auto result = pipeline.correspondence(progress);
    if (result->status == core::Status::Cancelled || progress.cancelled()) throwCancelled();
    return [this, key, result] {
      if (!hold(Stage::Correspondence, key)) return;
      correspondence_ = result;
      if (result->status != core::Status::Ok) failed_.insert({Stage::Correspondence, key});
      if (!pairsEdited_) pairs_ = std::make_shared<const core::FeaturePairs>(result->pairs);
      emit resultsChanged(Stage::Correspondence);
    };
  });
}

void PipelineController::runFeatureMap(const Plan& plan) {
  const core::StageKey key = plan.keys.interSurface;
  enqueuePipeline(plan, {{Stage::FeatureMap, key}}, Stage::FeatureMap, [this, key](core::Pipeline& pipeline, core::Progress& progress) -> Commit {
    const auto inter = pipeline.interSurfaceMap(progress);
    check(inter->status, inter->message, std::string());
    auto result = inter;
    return [this, key, result] {
      if (!hold(Stage::FeatureMap, key)) return;
      featureMap_ = result;
      emit resultsChanged(Stage::FeatureMap);
    };
  });
}

void PipelineController::runMerge(const Plan& plan) {
  const core::StageKey key = keyOf(plan, Stage::Merge);
  enqueuePipeline(plan, {{Stage::Merge, key}}, Stage::Merge, [this, key](core::Pipeline& pipeline, core::Progress& progress) -> Commit {
    auto state = std::make_shared<MorphState>();
    core::SubProgress mergeProgress(progress, 0.0, 0.6), pathProgress(progress, 0.6, 0.7), keyProgress(progress, 0.7, 0.95);
    // The morph ends at B as aligned to A: the frame its sphere map was computed in.
    const auto merged = pipeline.merge(mergeProgress);
    check(merged->status, merged->message, std::string());
    state->merge = *merged;
    const auto inter = pipeline.interSurfaceMap(progress);
    state->featureMapUsed = inter->featureMapUsed || inter->lowDistortionUsed;
    state->byIndex = inter->byIndex;
    state->mapDistortion = core::measureMapDistortion(state->merge.merged.VA, state->merge.merged.VB, state->merge.merged.F);
    core::PathKeyFrames keys;
    if (const auto path = pipeline.morphPath(pathProgress)) {
      check(path->status, path->message, std::string());
      state->path = path->path;
      state->turnedParts = path->stats.turnedPatches;
      const core::MergedMesh& m = state->merge.merged;
      const double diag = std::max(core::boundingBoxDiagonal(m.VA), core::boundingBoxDiagonal(m.VB));
      keys = core::samplePathKeyFrames(*state->path, diag, 1e-3, keyProgress);
    }
    state->gpu = std::make_shared<const MorphData>(morphDataFromMerged(state->merge.merged, keys));
    progress.report(1.0, "morph data");
    return [this, key, state] {
      if (!hold(Stage::Merge, key)) return;
      heldKey_[Stage::Morph] = key;
      morph_ = state;
      emit resultsChanged(Stage::Morph);
    };
  });
}

} // namespace spheremorph::ui
