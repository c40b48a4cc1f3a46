// The pipeline stages after loading, run by PipelineController: sphere maps (A and B at once on
// two threads when both are due), the feature correspondence, the feature-constrained map of B,
// the merge and the morph's GPU data.
#include "core/common/parallel_for.h"
#include "core/common/parallel_progress.h"
#include "core/merge/sphere_predicates.h"
#include "ui/morph_builder.h"
#include "ui/pipeline_controller.h"

#include <exception>

namespace spheremorph::ui {

namespace {

[[noreturn]] void throwCancelled() { throw core::Error(core::Status::Cancelled, "cancelled"); }

// Turns a stage's status into an exception the worker reports (or a cancel).
void check(core::Status status, const std::string& message, const std::string& name) {
  if (status == core::Status::Cancelled) throwCancelled();
  if (status != core::Status::Ok) throw core::Error(status, name.empty() ? message : name + ": " + message);
}

bool differs(const Eigen::Matrix4d& x, const Eigen::Matrix4d& y) { return (x.array() != y.array()).any(); }

// Maps `model` (moved by `transform` first) onto the sphere and classifies every face's orientation.
std::shared_ptr<SphereState> computeSphereState(const ModelState& model, const Eigen::Matrix4d& transform,
                                                const core::SphereMapOptions& opts, core::Progress& progress) {
  auto state = std::make_shared<SphereState>();
  state->transform = transform;
  state->map = core::computeSphereMap(core::transformedMesh(model.mesh, transform), opts, progress);
  check(state->map.status, state->map.message, model.mesh.name);
  const auto& X = state->map.sphere;
  const auto& F = model.mesh.F;
  state->orientation.resize(static_cast<std::size_t>(F.rows()));
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = X.row(F(f, 0)).transpose(), b = X.row(F(f, 1)).transpose(), c = X.row(F(f, 2)).transpose();
    const int o = core::sphereOrientation(a, b, c);
    state->orientation[static_cast<std::size_t>(f)] = static_cast<signed char>(o);
    if (o < 0) ++state->flipped;
  }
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

Eigen::Matrix4d PipelineController::alignmentOfB() const {
  const bool aligned = options_.features && current_.count(Stage::Correspondence) && correspondence_ &&
                       correspondence_->status == core::Status::Ok;
  return aligned ? correspondence_->bTransform : Eigen::Matrix4d::Identity();
}

void PipelineController::invalidate(std::initializer_list<Stage> stages) {
  for (Stage s : stages) {
    current_.erase(s);
    failed_.erase(s);
  }
  schedule();
}

void PipelineController::enqueueStage(std::vector<Stage> stages, const QString& name, Work work) {
  queue_.push_back(Job{name, std::move(work), -1, std::move(stages)});
  startNext();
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
  invalidate({Stage::FeatureMap, Stage::Merge, Stage::Morph});
}

void PipelineController::setOptions(const PipelineOptions& options) {
  const PipelineOptions old = options_;
  options_ = options;
  paused_ = false;
  if (old.initialMap != options.initialMap || old.orientationEpsilon != options.orientationEpsilon)
    invalidate({Stage::SphereA, Stage::SphereB, Stage::FeatureMap, Stage::Merge, Stage::Morph});
  if (old.features != options.features || old.autoPairs != options.autoPairs) {
    if (old.autoPairs != options.autoPairs) pairsEdited_ = false;
    invalidate({Stage::Correspondence, Stage::FeatureMap, Stage::Merge, Stage::Morph});
  }
  if (old.featureEpsilonDeg != options.featureEpsilonDeg) invalidate({Stage::FeatureMap, Stage::Merge, Stage::Morph});
}

bool PipelineController::ready(int slot) const { return models_[slot] && morphable(models_[slot]->report); }

void PipelineController::schedule() {
  if (!autoRun_ || paused_ || running_ || !queue_.empty()) return;
  auto pending = [this](Stage s) { return !current_.count(s) && !failed_.count(s); };
  const bool both = ready(0) && ready(1);
  // With features on, B is mapped after the correspondence has aligned it to A (Algorithm 4). A's
  // map waits for it too, so that both maps run together once B's frame is known.
  if (options_.features && both && pending(Stage::Correspondence)) return runCorrespondence();
  if (ready(1) && current_.count(Stage::SphereB) && spheres_[1] && differs(spheres_[1]->transform, alignmentOfB())) {
    for (Stage s : {Stage::SphereB, Stage::FeatureMap, Stage::Merge, Stage::Morph}) current_.erase(s);
  }
  // Both maps at once when both are due; else the one that is (B missing, mapped or failed).
  if (both && pending(Stage::SphereA) && pending(Stage::SphereB)) return runSpheres();
  if (ready(0) && pending(Stage::SphereA)) return runSphere(0);
  if (ready(1) && pending(Stage::SphereB)) return runSphere(1);
  if (!both) return;
  const bool correspondenceOk = options_.features && current_.count(Stage::Correspondence) && correspondence_ &&
                                correspondence_->status == core::Status::Ok;
  if (!current_.count(Stage::SphereA) || !current_.count(Stage::SphereB)) return;
  if (correspondenceOk && pairs_ && pairs_->enabledCount() > 0 && pending(Stage::FeatureMap)) return runFeatureMap();
  // The merge waits for the feature map when one is due (it may also have failed: then B's own map).
  const bool featureDue = correspondenceOk && pairs_ && pairs_->enabledCount() > 0;
  if (featureDue && !current_.count(Stage::FeatureMap) && !failed_.count(Stage::FeatureMap)) return;
  if (options_.features && !current_.count(Stage::Correspondence) && !failed_.count(Stage::Correspondence)) return;
  if (pending(Stage::Merge)) return runMerge();
}

void PipelineController::runSphere(int slot) {
  const auto model = models_[slot];
  const Stage stage = slot == 0 ? Stage::SphereA : Stage::SphereB;
  core::SphereMapOptions opts;
  opts.init = options_.initialMap;
  opts.epsilon = options_.orientationEpsilon;
  const Eigen::Matrix4d transform = slot == 0 ? Eigen::Matrix4d::Identity() : alignmentOfB();
  enqueueStage({stage}, slot == 0 ? tr("Sphere map of A") : tr("Sphere map of B"), [this, slot, model, stage, opts, transform](core::Progress& progress) -> Commit {
    auto state = computeSphereState(*model, transform, opts, progress);
    return [this, slot, model, stage, state] {
      if (models_[slot] != model) return;
      spheres_[slot] = state;
      current_.insert(stage);
      emit resultsChanged(stage);
    };
  });
}

void PipelineController::runSpheres() {
  const std::shared_ptr<const ModelState> models[2] = {models_[0], models_[1]};
  core::SphereMapOptions opts;
  opts.init = options_.initialMap;
  opts.epsilon = options_.orientationEpsilon;
  const Eigen::Matrix4d transformB = alignmentOfB();
  enqueueStage({Stage::SphereA, Stage::SphereB}, tr("Sphere maps of A and B"), [this, models, opts, transformB](core::Progress& progress) -> Commit {
    // The two maps run at once, here and on a second thread (which inherits this worker's lower
    // priority); the parent sees the mean of their fractions and cancels both.
    core::ParallelProgress both(progress, 2);
    std::shared_ptr<const SphereState> states[2];
    std::exception_ptr thrown[2];  // looked at here, after the join
    const Eigen::Matrix4d transforms[2] = {Eigen::Matrix4d::Identity(), transformB};
    auto mapModel = [&](int i) {
      try {
        states[i] = computeSphereState(*models[i], transforms[i], opts, both.child(i));
      } catch (...) {
        thrown[i] = std::current_exception();
      }
    };
    core::parallelFor(2, 2, [&](int i, int) { mapModel(i); });
    if (progress.cancelled() || (thrown[0] && isCancel(thrown[0])) || (thrown[1] && isCancel(thrown[1]))) throwCancelled();
    const Stage stages[2] = {Stage::SphereA, Stage::SphereB};
    Commit commit = [this, models, states, stages] {
      for (int i = 0; i < 2; ++i) {
        if (!states[i] || models_[i] != models[i]) continue;
        spheres_[i] = states[i];
        current_.insert(stages[i]);
        emit resultsChanged(stages[i]);
      }
    };
    std::string message;
    std::vector<Stage> failed;
    for (int i = 0; i < 2; ++i) {
      if (!thrown[i]) continue;
      // check() names the model; other exceptions (out of memory, ...) get its name here.
      std::string what = messageOf(thrown[i]);
      const std::string& name = models[i]->mesh.name;
      if (!name.empty() && what.rfind(name, 0) != 0) what = name + ": " + what;
      message += (message.empty() ? "" : "; ") + what;
      failed.push_back(stages[i]);
    }
    if (!failed.empty()) throw PartialFailure(message, std::move(commit), std::move(failed));
    return commit;
  });
}

void PipelineController::runCorrespondence() {
  const auto a = models_[0], b = models_[1];
  core::FeatureCorrespondenceOptions opts;
  opts.autoPairs = options_.autoPairs;
  opts.epsilonDeg = options_.featureEpsilonDeg;
  if (pairsEdited_ && pairs_) {
    for (const auto& p : pairs_->pairs)
      if (p.origin == core::PairOrigin::Manual) opts.manualPairs.pairs.push_back(p);
  }
  enqueueStage({Stage::Correspondence}, tr("Feature correspondence"), [this, a, b, opts](core::Progress& progress) -> Commit {
    auto result = std::make_shared<core::FeatureCorrespondenceResult>(core::computeFeatureCorrespondence(a->mesh, b->mesh, opts, progress));
    if (result->status == core::Status::Cancelled) throwCancelled();
    return [this, a, b, result] {
      if (models_[0] != a || models_[1] != b) return;
      correspondence_ = result;
      current_.insert(Stage::Correspondence);
      if (result->status != core::Status::Ok) failed_.insert(Stage::Correspondence);
      if (!pairsEdited_) pairs_ = std::make_shared<const core::FeaturePairs>(result->pairs);
      emit resultsChanged(Stage::Correspondence);
    };
  });
}

void PipelineController::runFeatureMap() {
  const auto b = models_[1];
  const auto sa = spheres_[0], sb = spheres_[1];
  const auto pairs = pairs_;
  core::FeatureCorrespondenceOptions opts;
  opts.epsilonDeg = options_.featureEpsilonDeg;
  enqueueStage({Stage::FeatureMap}, tr("Feature-constrained map of B"), [this, b, sa, sb, pairs, opts](core::Progress& progress) -> Commit {
    auto result = std::make_shared<core::FeatureMapResult>(
        core::computeFeatureCorrespondenceMap(b->mesh.F, sa->map.sphere, sb->map.sphere, *pairs, opts, progress));
    check(result->status, result->message, std::string());
    return [this, sa, sb, pairs, result] {
      if (spheres_[0] != sa || spheres_[1] != sb || pairs_ != pairs) return;
      featureMap_ = result;
      current_.insert(Stage::FeatureMap);
      emit resultsChanged(Stage::FeatureMap);
    };
  });
}

void PipelineController::runMerge() {
  const auto a = models_[0], b = models_[1];
  const auto sa = spheres_[0], sb = spheres_[1];
  const auto fm = current_.count(Stage::FeatureMap) ? featureMap_ : nullptr;
  enqueueStage({Stage::Merge}, tr("Merging the two maps"), [this, a, b, sa, sb, fm](core::Progress& progress) -> Commit {
    auto state = std::make_shared<MorphState>();
    const core::MatX3d& sphereB = fm ? fm->sphere : sb->map.sphere;
    core::SubProgress mergeProgress(progress, 0.0, 0.9);
    // The morph ends at B as aligned to A: the frame its sphere map was computed in.
    state->merge = core::mergeSphereMaps(a->mesh, sa->map.sphere, core::transformedMesh(b->mesh, sb->transform), sphereB, {},
                                         mergeProgress);
    check(state->merge.status, state->merge.message, std::string());
    state->featureMapUsed = fm != nullptr;
    state->gpu = std::make_shared<const MorphData>(morphDataFromMerged(state->merge.merged));
    progress.report(1.0, "morph data");
    return [this, a, b, sa, sb, state] {
      if (models_[0] != a || models_[1] != b || spheres_[0] != sa || spheres_[1] != sb) return;
      morph_ = state;
      current_.insert(Stage::Merge);
      current_.insert(Stage::Morph);
      emit resultsChanged(Stage::Morph);
    };
  });
}

} // namespace spheremorph::ui
