#pragma once
// The pipeline of a morph, described once (issue 16, STYLE "One pipeline, two drivers"): load,
// validate, analysis, alignment and pairs, sphere maps, inter-surface map, merge, morph path,
// export. Each stage's result is held as shared_ptr<const T> in a PipelineStore under a key that
// hashes the stage's options and the keys of the results it used, so a changed input changes
// exactly the keys downstream of it and only those stages run again. The CLI's `morph` and the
// GUI's controller both drive it; a result is current when its key equals stageKeys(inputs).
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/features/feature_correspondence.h"
#include "core/features/low_distortion_map.h"
#include "core/merge/merge_maps.h"
#include "core/morph/frame_quality.h"
#include "core/morph/morph_path.h"
#include "core/mesh/mesh.h"
#include "core/mesh/validate.h"
#include "core/pipeline/pipeline_options.h"
#include "core/pipeline/pipeline_store.h"
#include "core/pipeline/stage.h"
#include "core/sphere/sphere_map.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace spheremorph::core {

// A model handed to the pipeline, with the key of its content (computed once).
struct PipelineModel {
  std::shared_ptr<const Mesh> mesh;
  StageKey key = 0;
};

// Wraps a mesh as a pipeline model: its key hashes positions, faces, attributes and name.
PipelineModel pipelineModel(std::shared_ptr<const Mesh> mesh);

// The load stage: reads a model file (any format loadMesh() reads). Throws Error (BadInput for a
// file that cannot be read or parsed), the I/O boundary the drivers catch.
PipelineModel loadPipelineModel(const std::string& path);

// What the pipeline computes from.
struct PipelineInputs {
  PipelineModel models[2];                  // A and B
  PipelineOptions options;
  FeaturePairs givenPairs;                  // manual pairs for the correspondence (CLI: CSV, landmarks)
  std::optional<FeaturePairs> editedPairs;  // the user's pairs: replace the correspondence's (GUI edits)
};

// Every stage's key for one set of inputs (0: the stage does not run for these inputs).
struct StageKeys {
  StageKey model[2] = {0, 0};     // Load / Validate
  StageKey analysis[2] = {0, 0};  // 0 when features are off
  StageKey correspondence = 0;    // 0 when features are off
  StageKey alignedB = 0;          // B in A's frame (B's own key when features are off)
  StageKey sphere[2] = {0, 0};    // A's map; the map of aligned B (A's key when B morphs by index)
  StageKey pairs = 0;             // the pairs the inter-surface map honours
  StageKey interSurface = 0;
  StageKey merge = 0;
  StageKey morphPath = 0;         // 0 when the path is linear (nothing to build)
  bool operator==(const StageKeys&) const = default;
};

// The keys of `inputs`; cheap (the model keys are computed once, in pipelineModel()).
StageKeys stageKeys(const PipelineInputs& inputs);

// True when `inputs` morph vertex i of A into vertex i of B: the models share their faces, the
// option asks for it (--same-mesh index) and every enabled manual pair joins a vertex to itself.
bool morphsByIndex(const PipelineInputs& inputs);

// The sphere-map options both drivers use for `options` (`cacheDir`: the persistent store).
SphereMapOptions sphereMapOptions(const PipelineOptions& options, const std::string& cacheDir = {});
// The feature options both drivers use for `options` and the given manual pairs.
FeatureCorrespondenceOptions featureOptions(const PipelineOptions& options, const FeaturePairs& givenPairs = {});

// Result of the validate stage.
struct ValidationResult {
  Status status = Status::Ok;  // BadInput when the model cannot be morphed
  std::string message;         // "<name>: <why>" when not Ok
  ValidationReport report;
};

// Result of the inter-surface map stage: B's map as the merge uses it.
struct InterSurfaceMapResult {
  Status status = Status::Ok;
  std::string message;
  MatX3d sphereA;              // #VA x 3 unit vectors: A's map as the merge uses it (moved by the low-distortion map)
  MatX3d sphereB;              // #VB x 3 unit vectors: B's map, moved towards A's at the pairs
  FeaturePairs pairs;          // the pairs it honours
  bool featureMapUsed = false; // the thesis's feature map ran (--map thesis with enabled pairs)
  FeatureMapResult featureMap; // the feature-constrained map (thesis §3.2.4) when used
  bool lowDistortionUsed = false;        // the low-distortion map ran (--map low-distortion)
  LowDistortionMapResult lowDistortion;  // ... and what it achieved
  bool byIndex = false;  // the models share their faces: B's map is A's, vertex by vertex (--same-mesh index)
};

// How a run of the pipeline ended: the first stage that failed or was cancelled, or Ok.
struct PipelineOutcome {
  Status status = Status::Ok;
  std::string message;  // names the model or stage ("cow.off: ...", "features: ...")
  StageId stage = StageId::Load;
  bool outOfMemory = false;  // an allocation failed (the message says what to try)
};

// Computes stage results for one snapshot of the inputs, reusing every stored result whose key
// matches and storing what it computes (failed results too: they are retried when the inputs
// change). Getters compute missing dependencies first; each throws Error when a dependency failed
// (a broken precondition: run() checks every status in order). Cancelled results are never stored.
class Pipeline {
public:
  // `store` is shared by every Pipeline of a driver (and by threads); never null.
  Pipeline(PipelineInputs inputs, std::shared_ptr<PipelineStore> store);

  // The inputs this pipeline computes from.
  [[nodiscard]] const PipelineInputs& inputs() const { return inputs_; }
  // Their stage keys (what the results are stored and looked up under).
  [[nodiscard]] const StageKeys& keys() const { return keys_; }
  // The store shared with the driver's other pipelines.
  [[nodiscard]] const std::shared_ptr<PipelineStore>& store() const { return store_; }
  // True when the features stages (analysis, correspondence) run for these inputs.
  [[nodiscard]] bool featuresOn() const { return inputs_.options.features; }

  // Validation of model `slot` (0 = A, 1 = B).
  std::shared_ptr<const ValidationResult> validation(int slot);
  // Concavity, regions, graph and feature points of model `slot` (features on only).
  std::shared_ptr<const FeatureAnalysis> analysis(int slot, Progress& progress);
  // Alignment of B to A and the pairs found plus the given ones (features on only).
  std::shared_ptr<const FeatureCorrespondenceResult> correspondence(Progress& progress);
  // morphsByIndex(inputs()): then B's sphere map is A's and the morph needs no correspondence.
  [[nodiscard]] bool byIndex() const { return byIndex_; }
  // The transform that moves B into A's frame: the alignment (by index, alignByIndex()); the
  // identity when features are off.
  Eigen::Matrix4d bTransform(Progress& progress);
  // B moved into A's frame by bTransform() (B itself when features are off).
  std::shared_ptr<const Mesh> alignedB(Progress& progress);
  // The pairs the inter-surface map honours: the edited ones, else the correspondence's, else the given.
  std::shared_ptr<const FeaturePairs> pairs(Progress& progress);
  // The sphere map of A (slot 0) or of aligned B (slot 1; by index, A's); persisted in the store's folder.
  std::shared_ptr<const SphereMapResult> sphereMap(int slot, Progress& progress);
  // Both sphere maps, the missing ones at once on two threads (core::parallelFor).
  void sphereMaps(Progress& progress);
  // B's map made to agree with A's: the low-distortion map (default), or the thesis's feature map
  // (§3.2.4; B's own map when no pair is enabled).
  std::shared_ptr<const InterSurfaceMapResult> interSurfaceMap(Progress& progress);
  // The merged mesh of A and aligned B (thesis §2.3).
  std::shared_ptr<const MergeResult> merge(Progress& progress);
  // The rigid morph path of merge()'s mesh (built once, evaluated per t); null for the linear path.
  std::shared_ptr<const MorphPathResult> morphPath(Progress& progress);

  // Runs every stage up to and including `last` (MorphPath at most; export is exportMorph()), with
  // `progress` split over the stages that run; stops at the first failure or cancel.
  PipelineOutcome run(StageId last, Progress& progress);
  // Seconds per stage computed by run(), in order ("features", "spheremap_a", "spheremap_b",
  // "feature_map", "merge", "path_setup"); a result taken from the store counts as computed in ~0 s.
  [[nodiscard]] const std::vector<std::pair<std::string, double>>& timings() const { return timings_; }
  // The process's peak resident memory in MB after each stage run() completed, in order (by
  // stageName); the peak is the process's, so it never falls from one stage to the next.
  [[nodiscard]] const std::vector<std::pair<std::string, double>>& peakMemory() const { return peakMemory_; }

private:
  PipelineOutcome runStep(StageId stage, Progress& progress);

  PipelineInputs inputs_;
  StageKeys keys_;
  std::shared_ptr<PipelineStore> store_;
  bool byIndex_ = false;  // see byIndex()
  std::vector<std::pair<std::string, double>> timings_;
  std::vector<std::pair<std::string, double>> peakMemory_;
};

// Options of the export stage.
struct ExportOptions {
  std::string dir;           // output folder (created if missing)
  int frames = 30;           // >= 2 (frame formats)
  std::string format = "obj";  // obj, ply, or gltf (one DIR/morph.gltf)
};

// What exportMorph() wrote.
struct ExportResult {
  Status status = Status::Ok;
  std::string message;
  std::vector<std::string> files;
  std::vector<FrameQuality> quality;  // one entry per written frame (glTF: per key frame)
  double pathSeconds = 0;             // time spent evaluating the path's frames
  double keyDeviation = 0;            // glTF along a path: the key frames' blend against the path
  bool outOfMemory = false;           // an allocation failed (the message says what to try)
};

// The export stage: writes the morph of `merged` as frames or a glTF morph (every file atomically),
// along `path` (null: linear).
ExportResult exportMorph(const MergedMesh& merged, const ExportOptions& options, Progress& progress,
                         const MorphPath* path = nullptr);

} // namespace spheremorph::core
