#include "ui/pipeline_controller.h"

#include "core/common/status.h"
#include "core/io/load_mesh.h"
#include "ui/render_data.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QPromise>
#include <QStandardPaths>
#include <QtConcurrent>
#include <new>
#include <algorithm>
#include <atomic>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace spheremorph::ui {

namespace {

// Adapts core's Progress to the worker's QPromise: reports become progress value and text,
// cancellation is the future's cancel flag. Solvers may report from several threads thousands
// of times a second; each forward takes the future's mutex, which the GUI thread needs too, so
// at most one report per 20 ms gets through (lock-free), and the last one (1.0) always does.
class PromiseProgress : public core::Progress {
public:
  explicit PromiseProgress(QPromise<PipelineController::Outcome>& promise) : promise_(promise) {}
  void report(double fraction, std::string_view stage) override {
    const int value = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 1000.0);
    const qint64 now = clock_.nsecsElapsed();
    qint64 last = last_.load(std::memory_order_relaxed);
    if (value < 1000 && now - last < 20'000'000) return;
    if (!last_.compare_exchange_strong(last, now)) return;  // another thread forwards this one
    promise_.setProgressValueAndText(value, QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size())));
  }
  [[nodiscard]] bool cancelled() const override { return promise_.isCanceled(); }

private:
  QPromise<PipelineController::Outcome>& promise_;
  QElapsedTimer clock_ = [] {
    QElapsedTimer t;
    t.start();
    return t;
  }();
  std::atomic<qint64> last_{-20'000'000};
};

// Worker threads run at a lower priority than the GUI thread (Linux: a per-thread nice value,
// inherited by the solver's own threads), so a stage that keeps every core busy never makes
// the window wait for the CPU.
void lowerWorkerPriority() {
#ifdef __linux__
  const auto tid = static_cast<id_t>(syscall(SYS_gettid));
  if (getpriority(PRIO_PROCESS, tid) < 5) setpriority(PRIO_PROCESS, tid, 5);
#endif
}

// The key and the render surface of a model just loaded or repaired (on the worker).
void prepare(ModelState& state, int slot) {
  state.key = core::pipelineModel(std::shared_ptr<const core::Mesh>(std::shared_ptr<void>(), &state.mesh)).key;
  SurfaceData surface = surfaceFromMesh(state.mesh, modelColor(slot));
  addTexture(surface, state.mesh, state.diffuse);
  state.surface = std::make_shared<const SurfaceData>(std::move(surface));
}

} // namespace

bool morphable(const core::ValidationReport& r) { return core::morphabilityProblem(r).empty(); }

QString PipelineController::sphereCacheFolder() {
  const QString base = QStandardPaths::writableLocation(QStandardPaths::CacheLocation);
  return base.isEmpty() ? QString() : base + QStringLiteral("/sphere-maps");
}

PipelineController::PipelineController(QObject* parent)
    : QObject(parent), store_(std::make_shared<core::PipelineStore>(sphereCacheFolder().toStdString(), 6)) {}

PipelineController::~PipelineController() {
  queue_.clear();
  if (running_) {
    running_->disconnect(this);
    running_->future().cancel();
    running_->waitForFinished();
  }
}

std::shared_ptr<const ModelState> PipelineController::model(int slot) const { return models_[slot & 1]; }

void PipelineController::enqueue(const QString& stage, Work work, int modelSlot) {
  queue_.push_back(Job{Stage::Other, stage, std::move(work), modelSlot, {}});
  startNext();
}

void PipelineController::enqueue(Stage stage, Work work, int modelSlot) {
  queue_.push_back(Job{stage, stageTitle(stage), std::move(work), modelSlot, {}});
  startNext();
}

QString PipelineController::stageTitle(Stage stage) {
  switch (stage) {
  case Stage::SphereA: return tr("Sphere map of A");
  case Stage::SphereB: return tr("Sphere map of B");
  case Stage::SphereMaps: return tr("Sphere maps of A and B");
  case Stage::Correspondence: return tr("Feature correspondence");
  case Stage::FeatureMap: return tr("Inter-surface map");
  case Stage::Merge:
  case Stage::Morph: return tr("Merging the two maps");
  case Stage::LoadA: return tr("Loading model A");
  case Stage::LoadB: return tr("Loading model B");
  case Stage::RepairA: return tr("Repairing model A");
  case Stage::RepairB: return tr("Repairing model B");
  case Stage::Export: return tr("Exporting mesh frames");
  case Stage::Other: break;
  }
  return QString();
}

void PipelineController::startNext() {
  if (running_ || queue_.empty()) return;
  Job job = std::move(queue_.front());
  queue_.pop_front();
  runningStage_ = job.stage;
  runningId_ = job.id;
  runningSlot_ = job.modelSlot;
  runningPipelineStages_ = std::move(job.pipelineStages);
  running_ = new QFutureWatcher<Outcome>(this);
  connect(running_, &QFutureWatcher<Outcome>::progressValueChanged, this,
          [this](int v) { emit progressChanged(v / 1000.0, running_ ? running_->progressText() : QString()); });
  connect(running_, &QFutureWatcher<Outcome>::finished, this, &PipelineController::onFinished);
  QFuture<Outcome> future = QtConcurrent::run([work = std::move(job.work)](QPromise<Outcome>& promise) {
    lowerWorkerPriority();
    promise.setProgressRange(0, 1000);
    PromiseProgress progress(promise);
    Outcome out;
    try {
      out.commit = work(progress);
    } catch (const PartialFailure& e) {
      out.error = QString::fromStdString(e.what());
      out.commit = e.commit;
      out.failed = e.failed;
    } catch (const core::Error& e) {
      if (e.status() == core::Status::Cancelled)
        out.cancelled = true;
      else
        out.error = QString::fromStdString(e.what());
    } catch (const std::bad_alloc&) {
      out.error = QString::fromStdString(core::outOfMemoryMessage("this step"));
    } catch (const std::exception& e) {
      out.error = QString::fromStdString(e.what());
    }
    if (promise.isCanceled()) out.cancelled = true;
    promise.addResult(std::move(out));
  });
  running_->setFuture(future);
  emit busyChanged(true);
  emit stageStarted(runningStage_, runningId_);
}

void PipelineController::onFinished() {
  QFutureWatcher<Outcome>* watcher = running_;
  const QString stage = runningStage_;
  const Stage id = runningId_;
  runningId_ = Stage::Other;
  const int slot = runningSlot_;
  const std::vector<KeyedStage> pipelineStages = std::move(runningPipelineStages_);
  running_ = nullptr;
  runningSlot_ = -1;
  runningPipelineStages_.clear();
  runningStage_.clear();
  watcher->deleteLater();
  const QFuture<Outcome> future = watcher->future();
  Outcome out;
  bool cancelled = future.isCanceled();
  if (!cancelled && future.resultCount() > 0) out = future.result();
  cancelled = cancelled || out.cancelled;
  if (cancelled) {
    emit stageCancelled(stage, id);
  } else if (!out.error.isEmpty()) {
    for (const KeyedStage& s : pipelineStages)
      if (out.failed.empty() || std::find(out.failed.begin(), out.failed.end(), s.first) != out.failed.end()) failed_.insert(s);
    if (out.commit) out.commit();  // what succeeded beside the failure
    lastError_ = stage + QStringLiteral(": ") + out.error;
    emit stageFailed(stage, out.error, id);
    if (slot >= 0) emit modelFailed(slot, out.error);
  } else {
    if (out.commit) out.commit();
    emit stageFinished(stage, id);
  }
  if (!queue_.empty()) {
    startNext();
    return;
  }
  schedule();
  if (!running_) {
    emit busyChanged(false);
    emit idle();
  }
}

void PipelineController::cancel() {
  queue_.clear();
  paused_ = true;
  if (running_) running_->future().cancel();
}

void PipelineController::setModel(int slot, std::shared_ptr<const ModelState> state) {
  models_[slot] = std::move(state);
  pipelineModels_[slot] = core::PipelineModel{std::shared_ptr<const core::Mesh>(models_[slot], &models_[slot]->mesh), models_[slot]->key};
  // Results computed from the old model no longer describe anything on screen: drop them.
  spheres_[slot].reset();
  for (Stage s : {slot == 0 ? Stage::SphereA : Stage::SphereB, Stage::Correspondence, Stage::FeatureMap, Stage::Merge, Stage::Morph})
    heldKey_.erase(s);
  correspondence_.reset();
  featureMap_.reset();
  morph_.reset();
  pairs_.reset();
  pairsEdited_ = false;
  paused_ = false;
  lastError_.clear();
  schedule();
  emit modelChanged(slot);
}

void PipelineController::loadModel(int slot, const QString& path) {
  slot &= 1;
  const int ticket = ++requests_[slot];
  enqueue(slot == 0 ? Stage::LoadA : Stage::LoadB, [this, slot, path, ticket](core::Progress& progress) -> Commit {
    progress.report(0.0, "reading");
    auto state = std::make_shared<ModelState>();
    state->path = QFileInfo(path).absoluteFilePath();
    core::LoadResult loaded;
    try {
      loaded = core::loadMesh(path.toStdString());
    } catch (const core::Error& e) {
      // Messages from the loader name the problem; prefix the file as the CLI does.
      const std::string what = e.what();
      const std::string file = QFileInfo(path).fileName().toStdString();
      throw core::Error(e.status(), what.rfind(file, 0) == 0 ? what : file + ": " + what);
    }
    if (progress.cancelled()) throw core::Error(core::Status::Cancelled, "cancelled");
    progress.report(0.6, "validating");
    state->format = QString::fromStdString(loaded.format);
    state->loadNotes = loaded.notes;
    state->mesh = std::move(loaded.mesh);
    if (state->mesh.name.empty()) state->mesh.name = QFileInfo(path).fileName().toStdString();
    if (state->mesh.hasUV()) state->diffuse = firstTexture(state->mesh.materials, false);  // here, not on the GUI thread
    state->report = core::validateMesh(state->mesh);
    prepare(*state, slot);
    progress.report(1.0, "validating");
    return [this, slot, state, ticket] {
      if (requests_[slot] != ticket) return;  // a later load or repair of this slot wins
      setModel(slot, state);
    };
  }, slot);
}

void PipelineController::repairModel(int slot, const core::RepairOptions& options) {
  slot &= 1;
  const auto source = models_[slot];
  if (!source) return;
  const int ticket = ++requests_[slot];
  enqueue(slot == 0 ? Stage::RepairA : Stage::RepairB, [this, slot, source, options, ticket](core::Progress& progress) -> Commit {
    core::SubProgress repairProgress(progress, 0.0, 0.9);
    core::RepairResult repaired = core::repairMesh(source->mesh, options, repairProgress);
    if (progress.cancelled()) throw core::Error(core::Status::Cancelled, "cancelled");
    auto state = std::make_shared<ModelState>(*source);
    state->mesh = std::move(repaired.mesh);
    state->repairs = repaired.repairs;
    state->repaired = true;
    state->report = core::validateMesh(state->mesh);
    prepare(*state, slot);
    progress.report(1.0, "validating");
    return [this, slot, state, ticket] {
      if (requests_[slot] != ticket) return;
      setModel(slot, state);
    };
  }, slot);
}

} // namespace spheremorph::ui
