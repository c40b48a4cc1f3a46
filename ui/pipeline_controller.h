#pragma once
// The one object that runs pipeline stages off the GUI thread (QtConcurrent + QPromise): a driver
// of core/pipeline. Stage results live in one core::PipelineStore under their keys; the results
// shown are held with the key they were computed for, and a result is current only while that key
// equals the key the present inputs give (core::stageKeys). Widgets never call core algorithms;
// they ask the controller and listen to its signals.
#include "core/common/progress.h"
#include "core/pipeline/pipeline.h"
#include "core/mesh/mesh.h"
#include "core/mesh/repair.h"
#include "core/mesh/validate.h"
#include "ui/pipeline_results.h"
#include "ui/render_data.h"

#include <QFutureWatcher>
#include <QImage>
#include <QObject>
#include <QString>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <vector>

namespace spheremorph::ui {

// A model as loaded (and maybe repaired), with its validation report.
struct ModelState {
  QString path;
  QString format;
  core::Mesh mesh;
  QImage diffuse;  // the mesh's diffuse texture as read when it was loaded, or null
  core::ValidationReport report;
  std::vector<std::string> loadNotes;  // what the loader did (triangulated, welded, ...)
  std::vector<std::string> repairs;    // what repair changed; empty when not repaired
  bool repaired = false;
  // Made on the worker that loaded or repaired the model, so that a million-face model costs
  // the GUI thread neither its content key nor its render data:
  core::StageKey key = 0;                         // core::pipelineModel()'s key of `mesh`
  std::shared_ptr<const SurfaceData> surface;     // the shaded model in its slot's colour
};

// True when the pipeline can take this model: closed, genus 0 and facing outwards (the CLI's test).
bool morphable(const core::ValidationReport& report);

// Runs stages one at a time in a worker thread (the two sphere maps together, on two threads)
// and keeps their results.
class PipelineController : public QObject {
  Q_OBJECT
public:
  explicit PipelineController(QObject* parent = nullptr);
  ~PipelineController() override;

  // Loads and validates the model in `slot` (0 = A, 1 = B) in the background.
  void loadModel(int slot, const QString& path);
  // Repairs the loaded model in `slot` and validates the result in the background.
  void repairModel(int slot, const core::RepairOptions& options = {});
  // Stops the running stage and drops queued ones; the previous results stay in place.
  void cancel();

  [[nodiscard]] bool isBusy() const { return running_ != nullptr; }
  // Title of the running stage ("" when idle).
  [[nodiscard]] QString currentStage() const { return runningStage_; }
  // The running stage (Stage::Other when idle).
  [[nodiscard]] Stage currentStageId() const { return runningId_; }
  // The translated title shown for `stage` in the status bar ("Sphere maps of A and B", ...).
  static QString stageTitle(Stage stage);
  // The model in `slot`, or nullptr.
  [[nodiscard]] std::shared_ptr<const ModelState> model(int slot) const;
  // Stage results (nullptr until computed). A result stays available while it is recomputed
  // after an upstream edit; isCurrent() tells whether it matches the present inputs.
  // The folder where the window keeps sphere maps across sessions (the pipeline store's
  // persistent folder, the user's cache location + "/sphere-maps"); "" when there is none.
  static QString sphereCacheFolder();
  [[nodiscard]] std::shared_ptr<const SphereState> sphere(int slot) const { return spheres_[slot & 1]; }
  [[nodiscard]] std::shared_ptr<const core::FeatureCorrespondenceResult> correspondence() const { return correspondence_; }
  [[nodiscard]] std::shared_ptr<const core::FeaturePairs> pairs() const { return pairs_; }
  [[nodiscard]] std::shared_ptr<const core::InterSurfaceMapResult> featureMap() const { return featureMap_; }
  [[nodiscard]] std::shared_ptr<const MorphState> morph() const { return morph_; }
  [[nodiscard]] bool isCurrent(Stage stage) const;
  // The message of the most recent failure ("" when none since the last model change).
  [[nodiscard]] QString lastError() const { return lastError_; }

  // Replaces the feature pairs (user edit): the feature map, merge and morph are recomputed.
  void setPairs(const core::FeaturePairs& pairs);
  // True when the pairs are the user's (edited, imported or from a project), not the matcher's.
  [[nodiscard]] bool pairsEdited() const { return pairsEdited_; }
  // Changes the options; the stages they affect are recomputed.
  void setOptions(const PipelineOptions& options);
  [[nodiscard]] const PipelineOptions& options() const { return options_; }
  // With auto-run (default) the controller computes every missing stage after loading and edits.
  void setAutoRun(bool on);
  // Continues the pipeline after a cancel (cancel pauses auto-run).
  void resume();

  // Stores a finished stage's result; runs on the GUI thread.
  using Commit = std::function<void()>;
  // What a finished worker hands back to the GUI thread.
  struct Outcome {
    Commit commit;  // on a partial failure: stores the stages that succeeded
    QString error;
    bool cancelled = false;
    std::vector<Stage> failed;  // the stages that failed; empty: all of the job's stages
  };
  // Thrown by a Work that runs several stages at once when some of them failed: the others'
  // results still reach the GUI thread through `commit`.
  struct PartialFailure : std::runtime_error {
    // `message` names the models that failed and why.
    PartialFailure(const std::string& message, Commit commit, std::vector<Stage> failed)
        : std::runtime_error(message), commit(std::move(commit)), failed(std::move(failed)) {}
    Commit commit;              // stores the results of the stages that succeeded
    std::vector<Stage> failed;  // the stages that failed (not retried until their inputs change)
  };
  // A unit of background work: runs in the worker with a Progress and returns the function that
  // stores its result on the GUI thread. Public so tests can run a controllable stage.
  using Work = std::function<Commit(core::Progress&)>;
  // Queues a stage; it starts when the stages before it have finished.
  // `modelSlot` (0/1) names the model a failure is about, or -1.
  void enqueue(const QString& stage, Work work, int modelSlot = -1);
  // Queues a job of a named stage (its title from stageTitle()).
  void enqueue(Stage stage, Work work, int modelSlot = -1);

signals:
  void busyChanged(bool busy);
  // A stage started running.
  void stageStarted(const QString& stage, Stage id);
  // Progress of the running stage: fraction in 0..1 and the core's sub-stage text.
  void progressChanged(double fraction, const QString& text);
  // The model in `slot` was replaced (loaded or repaired).
  void modelChanged(int slot);
  // A stage finished and stored its result.
  void stageFinished(const QString& stage, Stage id);
  // A stage threw or reported failure; nothing was replaced.
  void stageFailed(const QString& stage, const QString& message, Stage id);
  // Loading or repairing the model in `slot` failed (after stageFailed); the old model stays.
  void modelFailed(int slot, const QString& message);
  // A stage was cancelled; nothing was replaced.
  void stageCancelled(const QString& stage, Stage id);
  // Every queued and running stage is done and nothing more will start by itself.
  void idle();
  // A stage result (sphere map, correspondence, pairs, feature map, morph) was replaced.
  void resultsChanged(Stage stage);

private:
  // A stage with the key it is computed for (what a failure is recorded under).
  using KeyedStage = std::pair<Stage, core::StageKey>;
  struct Job {
    Stage id = Stage::Other;
    QString stage;
    Work work;
    int modelSlot = -1;
    std::vector<KeyedStage> pipelineStages;  // marked failed for their keys when the job fails
  };
  // The inputs the pipeline runs on now, after the degradations the GUI makes: features off until
  // both models are in or when the correspondence failed (B's own frame), no pairs when the
  // feature map failed (B's own map).
  struct Plan {
    core::PipelineInputs inputs;
    core::StageKeys keys;
    bool features = false;  // the correspondence is part of the plan
  };
  [[nodiscard]] Plan plan() const;
  // The key `stage` has in `plan`.
  [[nodiscard]] static core::StageKey keyOf(const Plan& plan, Stage stage);
  // True when `stage` has no current result and did not fail for its present key.
  [[nodiscard]] bool pending(const Plan& plan, Stage stage) const;
  [[nodiscard]] bool failedFor(Stage stage, core::StageKey key) const;
  void startNext();
  void onFinished();
  void setModel(int slot, std::shared_ptr<const ModelState> state);
  void enqueueStage(std::vector<KeyedStage> stages, Stage id, Work work);
  // A stage computed through core::Pipeline: `work` gets a pipeline on the plan's inputs and the store.
  using PipelineWork = std::function<Commit(core::Pipeline&, core::Progress&)>;
  void enqueuePipeline(const Plan& plan, std::vector<KeyedStage> stages, Stage id, PipelineWork work);
  void schedule();
  bool ready(int slot) const;
  // Stores `result` of `stage` computed for `key` as the one shown, if it matches the present inputs.
  bool hold(Stage stage, core::StageKey key);
  void runSphere(const Plan& plan, int slot);
  // Maps A and B at once on two threads (as the CLI does); progress is the mean of the two.
  void runSpheres(const Plan& plan);
  void runCorrespondence(const Plan& plan);
  void runFeatureMap(const Plan& plan);
  void runMerge(const Plan& plan);

  std::deque<Job> queue_;
  QFutureWatcher<Outcome>* running_ = nullptr;
  QString runningStage_;
  Stage runningId_ = Stage::Other;
  int runningSlot_ = -1;
  std::vector<KeyedStage> runningPipelineStages_;
  std::shared_ptr<const ModelState> models_[2];
  core::PipelineModel pipelineModels_[2];  // the models with their content keys
  int requests_[2] = {0, 0};    // load/repair requests per slot; only the latest one commits
  // Every result computed this session (the sphere cache's role in memory): two generations of
  // inputs per stage, so undoing an edit or switching an option back reuses the earlier results.
  std::shared_ptr<core::PipelineStore> store_;  // results by stage key; sphere maps also on disk
  std::shared_ptr<const SphereState> spheres_[2];
  std::shared_ptr<const core::FeatureCorrespondenceResult> correspondence_;
  std::shared_ptr<const core::FeaturePairs> pairs_;
  std::shared_ptr<const core::InterSurfaceMapResult> featureMap_;
  std::shared_ptr<const MorphState> morph_;
  std::map<Stage, core::StageKey> heldKey_;    // the key each shown result was computed for
  std::set<KeyedStage> failed_;                // stages that failed for a key (not retried for it)
  bool pairsEdited_ = false;  // the user's pairs replace the automatic ones
  PipelineOptions options_;
  bool autoRun_ = true;
  bool paused_ = false;
  QString lastError_;
};

} // namespace spheremorph::ui
