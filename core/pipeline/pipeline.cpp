#include "core/pipeline/pipeline.h"

#include "core/common/hash.h"
#include "core/common/memory.h"
#include "core/common/parallel_for.h"
#include "core/common/parallel_progress.h"
#include "core/export/morph_export.h"
#include "core/features/alignment.h"
#include "core/io/load_mesh.h"
#include "core/merge/overlay_relaxation.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <new>
#include <filesystem>

namespace spheremorph::core {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Bumped when an algorithm's defaults change, so results stored under older keys are not reused.
constexpr int kAlgorithmVersion = 5;  // 4: the coarse-to-fine low-distortion map; 5: the relaxation in groups

void addPairs(Hasher& h, const FeaturePairs& pairs) {
  h.add(static_cast<std::uint64_t>(pairs.pairs.size()));
  for (const FeaturePair& p : pairs.pairs) h.add(p.a).add(p.b).add(p.origin).add(p.enabled).add(p.name);
}

// A failed dependency is a broken precondition of the stage that needs it.
template <class T>
const std::shared_ptr<const T>& require(const std::shared_ptr<const T>& result) {
  if (result->status != Status::Ok) throw Error(result->status, result->message);
  return result;
}

// True when a and b list the same faces over the same number of vertices: one mesh in two poses.
bool sameFaces(const Mesh& a, const Mesh& b) {
  return a.V.rows() == b.V.rows() && a.F.rows() == b.F.rows() && a.F == b.F;
}

// True when every enabled pair given by the user joins a vertex to the vertex of the same index.
bool givenPairsByIndex(const FeaturePairs& pairs) {
  return std::all_of(pairs.pairs.begin(), pairs.pairs.end(),
                     [](const FeaturePair& p) { return !p.enabled || p.origin == PairOrigin::Auto || p.a == p.b; });
}

} // namespace

bool morphsByIndex(const PipelineInputs& in) {
  const auto& a = in.models[0].mesh;
  const auto& b = in.models[1].mesh;
  return in.options.sameMeshByIndex && a && b && sameFaces(*a, *b) &&
         givenPairsByIndex(in.editedPairs ? *in.editedPairs : in.givenPairs);
}

PipelineModel pipelineModel(std::shared_ptr<const Mesh> mesh) {
  Hasher h;
  h.add("model").add(mesh->V).add(mesh->F).add(mesh->N).add(mesh->UV).add(mesh->T).add(mesh->faceMaterial).add(mesh->name);
  for (const Material& m : mesh->materials)
    h.add(m.name).add(m.diffuse.x()).add(m.diffuse.y()).add(m.diffuse.z()).add(m.diffuseTexture).add(m.normalMap);
  return PipelineModel{std::move(mesh), h.key()};
}

PipelineModel loadPipelineModel(const std::string& path) {
  return pipelineModel(std::make_shared<const Mesh>(loadMesh(path).mesh));
}

StageKeys stageKeys(const PipelineInputs& in) {
  StageKeys k;
  const PipelineOptions& o = in.options;
  const bool byIndex = morphsByIndex(in);
  for (int i = 0; i < 2; ++i) k.model[i] = in.models[i].key;
  if (o.features) {
    for (int i = 0; i < 2; ++i) k.analysis[i] = Hasher().add("analysis").add(kAlgorithmVersion).add(k.model[i]).key();
    Hasher h;
    h.add("correspondence").add(kAlgorithmVersion).add(k.model[0]).add(k.model[1]).add(k.analysis[0]).add(k.analysis[1]);
    h.add(o.autoPairs).add(o.pairMethod);
    addPairs(h, in.givenPairs);
    k.correspondence = h.key();
    k.alignedB = byIndex ? Hasher().add("aligned by index").add(k.model[0]).add(k.model[1]).key()
                         : Hasher().add("aligned").add(k.model[1]).add(k.correspondence).key();
  } else {
    k.alignedB = k.model[1];
  }
  const SphereMapOptions so = sphereMapOptions(o);
  const StageKey mapped[2] = {k.model[0], k.alignedB};
  for (int i = 0; i < 2; ++i)
    k.sphere[i] = Hasher().add("sphere").add(kAlgorithmVersion).add(mapped[i]).add(so.init).add(so.solver).add(so.epsilon).key();
  if (byIndex) k.sphere[1] = k.sphere[0];  // B's map is A's
  Hasher pairs;
  if (in.editedPairs) {
    addPairs(pairs.add("edited pairs"), *in.editedPairs);
  } else if (o.features && !byIndex) {
    pairs.add("pairs of").add(k.correspondence);
  } else {
    addPairs(pairs.add("given pairs"), in.givenPairs);
  }
  k.pairs = pairs.key();
  Hasher inter;
  inter.add("inter-surface").add(kAlgorithmVersion).add(k.sphere[0]).add(k.sphere[1]).add(k.pairs).add(o.map).add(o.sameMeshByIndex);
  if (o.map == InterSurfaceMethod::Thesis) inter.add(o.featureEpsilonDeg).add(o.featureSolver);  // they tune only it
  k.interSurface = inter.key();
  k.merge = Hasher().add("merge").add(kAlgorithmVersion).add(k.model[0]).add(k.alignedB).add(k.sphere[0]).add(k.interSurface).add(o.maxError).add(o.relaxOverlay).key();
  if (o.path == PathMethod::Rigid) k.morphPath = Hasher().add("morph path").add(kAlgorithmVersion).add(k.merge).key();
  return k;
}

SphereMapOptions sphereMapOptions(const PipelineOptions& options, const std::string& cacheDir) {
  SphereMapOptions so;
  so.init = options.initialMap;
  so.epsilon = options.orientationEpsilon;
  so.cacheDir = cacheDir;
  return so;
}

FeatureCorrespondenceOptions featureOptions(const PipelineOptions& options, const FeaturePairs& givenPairs) {
  FeatureCorrespondenceOptions fo;
  fo.autoPairs = options.autoPairs;
  fo.pairMethod = options.pairMethod;
  fo.epsilonDeg = options.featureEpsilonDeg;
  fo.map.solver = options.featureSolver;
  fo.manualPairs = givenPairs;
  return fo;
}

Pipeline::Pipeline(PipelineInputs inputs, std::shared_ptr<PipelineStore> store)
    : inputs_(std::move(inputs)), keys_(stageKeys(inputs_)), store_(std::move(store)), byIndex_(morphsByIndex(inputs_)) {
  if (!store_) store_ = std::make_shared<PipelineStore>();
}

std::shared_ptr<const ValidationResult> Pipeline::validation(int slot) {
  slot &= 1;
  if (auto found = store_->find<ValidationResult>(StageId::Validate, keys_.model[slot])) return found;
  const Mesh& mesh = *inputs_.models[slot].mesh;
  auto r = std::make_shared<ValidationResult>();
  r->report = validateMesh(mesh);
  if (const std::string problem = morphabilityProblem(r->report); !problem.empty()) {
    r->status = Status::BadInput;
    r->message = mesh.name + ": " + problem;
  }
  store_->put<ValidationResult>(StageId::Validate, keys_.model[slot], r);
  return r;
}

std::shared_ptr<const FeatureAnalysis> Pipeline::analysis(int slot, Progress& progress) {
  slot &= 1;
  if (!featuresOn()) throw Error(Status::Failed, "the feature analysis runs only with features on");
  if (auto found = store_->find<FeatureAnalysis>(StageId::Analysis, keys_.analysis[slot])) return found;
  auto r = std::make_shared<const FeatureAnalysis>(
      computeFeatureAnalysis(*inputs_.models[slot].mesh, featureOptions(inputs_.options).analysis, progress));
  if (r->status != Status::Cancelled) store_->put(StageId::Analysis, keys_.analysis[slot], r);
  return r;
}

std::shared_ptr<const FeatureCorrespondenceResult> Pipeline::correspondence(Progress& progress) {
  if (!featuresOn()) throw Error(Status::Failed, "the correspondence runs only with features on");
  if (auto found = store_->find<FeatureCorrespondenceResult>(StageId::Correspondence, keys_.correspondence)) return found;
  SubProgress pa(progress, 0.0, 0.4), pb(progress, 0.4, 0.8), rest(progress, 0.8, 1.0);
  const auto a = analysis(0, pa);
  if (a->status == Status::Cancelled) throw Error(Status::Cancelled, "cancelled");
  const auto b = analysis(1, pb);
  if (b->status == Status::Cancelled) throw Error(Status::Cancelled, "cancelled");
  auto r = std::make_shared<const FeatureCorrespondenceResult>(computeFeatureCorrespondence(
      *inputs_.models[0].mesh, *a, *inputs_.models[1].mesh, *b, featureOptions(inputs_.options, inputs_.givenPairs), rest));
  if (r->status != Status::Cancelled) store_->put(StageId::Correspondence, keys_.correspondence, r);
  return r;
}

Eigen::Matrix4d Pipeline::bTransform(Progress& progress) {
  if (!featuresOn()) return Eigen::Matrix4d::Identity();
  if (byIndex_) return alignByIndex(*inputs_.models[0].mesh, *inputs_.models[1].mesh);
  return require(correspondence(progress))->bTransform;
}

std::shared_ptr<const Mesh> Pipeline::alignedB(Progress& progress) {
  if (!featuresOn()) return inputs_.models[1].mesh;
  if (auto found = store_->find<Mesh>(StageId::Correspondence, keys_.alignedB)) return found;
  auto moved = std::make_shared<const Mesh>(transformedMesh(*inputs_.models[1].mesh, bTransform(progress)));
  store_->put(StageId::Correspondence, keys_.alignedB, moved);
  return moved;
}

std::shared_ptr<const FeaturePairs> Pipeline::pairs(Progress& progress) {
  if (inputs_.editedPairs) return std::make_shared<const FeaturePairs>(*inputs_.editedPairs);
  if (featuresOn() && !byIndex_) return std::make_shared<const FeaturePairs>(require(correspondence(progress))->pairs);
  return std::make_shared<const FeaturePairs>(inputs_.givenPairs);
}

std::shared_ptr<const SphereMapResult> Pipeline::sphereMap(int slot, Progress& progress) {
  slot &= 1;
  if (slot == 1 && byIndex_) return sphereMap(0, progress);
  if (auto found = store_->find<SphereMapResult>(StageId::SphereMap, keys_.sphere[slot])) return found;
  const auto mesh = slot == 0 ? inputs_.models[0].mesh : alignedB(progress);
  auto r = std::make_shared<const SphereMapResult>(
      computeSphereMap(*mesh, sphereMapOptions(inputs_.options, store_->persistentDir()), progress));
  if (r->status != Status::Cancelled) store_->put(StageId::SphereMap, keys_.sphere[slot], r);
  return r;
}

void Pipeline::sphereMaps(Progress& progress) {
  if (byIndex_) {  // B's map is A's
    sphereMap(0, progress);
    return;
  }
  alignedB(progress);  // before the threads: both maps then only read the store
  ParallelProgress both(progress, 2);
  // An exception in either map reaches the caller after both have stopped.
  parallelFor(2, 2, [&](int i, int) { sphereMap(i, both.child(i)); });
}

std::shared_ptr<const InterSurfaceMapResult> Pipeline::interSurfaceMap(Progress& progress) {
  if (auto found = store_->find<InterSurfaceMapResult>(StageId::InterSurfaceMap, keys_.interSurface)) return found;
  const auto sa = require(sphereMap(0, progress));
  const auto used = pairs(progress);
  auto r = std::make_shared<InterSurfaceMapResult>();
  r->pairs = *used;
  r->sphereA = sa->sphere;
  r->byIndex = byIndex_;
  // By index, vertex i of B sits where vertex i of A does on the sphere: nothing more to solve.
  const auto sb = byIndex_ ? sa : require(sphereMap(1, progress));
  r->sphereB = sb->sphere;
  if (!byIndex_ && inputs_.options.map == InterSurfaceMethod::LowDistortion) {
    const Mesh& a = *inputs_.models[0].mesh;
    const auto b = alignedB(progress);
    r->lowDistortionUsed = true;
    r->lowDistortion = computeLowDistortionMap(a.V, a.F, sa->sphere, b->V, b->F, sb->sphere, *used, {}, progress);
    r->status = r->lowDistortion.status;
    r->message = r->lowDistortion.message;
    if (r->status == Status::Ok) {
      r->sphereA = r->lowDistortion.sphereA;
      r->sphereB = r->lowDistortion.sphere;
    }
  } else if (!byIndex_ && used->enabledCount() > 0) {
    r->featureMapUsed = true;
    r->featureMap = computeFeatureCorrespondenceMap(alignedB(progress)->F, sa->sphere, sb->sphere, *used,
                                                    featureOptions(inputs_.options), progress);
    r->status = r->featureMap.status;
    r->message = r->featureMap.message;
    if (r->status == Status::Ok) r->sphereB = r->featureMap.sphere;
  }
  if (r->status != Status::Cancelled) store_->put<InterSurfaceMapResult>(StageId::InterSurfaceMap, keys_.interSurface, r);
  return r;
}

std::shared_ptr<const MergeResult> Pipeline::merge(Progress& progress) {
  if (auto found = store_->find<MergeResult>(StageId::Merge, keys_.merge)) return found;
  const auto inter = require(interSurfaceMap(progress));
  const double maxError = inputs_.options.maxError;
  const bool relax = inputs_.options.relaxOverlay;
  const double overlayEnd = maxError > 0 ? 0.3 : 1.0, mergeEnd = relax ? 0.5 * overlayEnd : overlayEnd;
  SubProgress overlay(progress, 0, mergeEnd), relaxing(progress, mergeEnd, overlayEnd), compaction(progress, overlayEnd, 1.0);
  const Mesh& a = *inputs_.models[0].mesh;
  const auto b = alignedB(progress);
  MergeResult exact = mergeSphereMaps(a, inter->sphereA, *b, inter->sphereB, {}, overlay);
  if (exact.status == Status::Ok && relax) {
    OverlayRelaxResult relaxed = relaxOverlay(exact.merged, a, *b, {}, relaxing);
    exact.status = relaxed.status;
    exact.message = relaxed.message;
    if (relaxed.status == Status::Ok) exact.merged = std::move(relaxed.merged);
    exact.relaxation = relaxed.stats;
  }
  if (exact.status == Status::Ok && maxError > 0) {
    CompactOptions co;
    co.maxError = maxError;
    CompactResult c = compactMergedMesh(exact.merged, a, *b, co, compaction);
    exact.status = c.status;
    exact.message = c.message;
    if (c.status == Status::Ok) exact.merged = std::move(c.merged);
    exact.compaction = c.stats;
  }
  auto r = std::make_shared<const MergeResult>(std::move(exact));
  if (r->status != Status::Cancelled) store_->put(StageId::Merge, keys_.merge, r);
  return r;
}

std::shared_ptr<const MorphPathResult> Pipeline::morphPath(Progress& progress) {
  if (inputs_.options.path != PathMethod::Rigid) return nullptr;
  if (auto found = store_->find<MorphPathResult>(StageId::MorphPath, keys_.morphPath)) return found;
  const auto merged = require(merge(progress));
  auto r = std::make_shared<const MorphPathResult>(buildMorphPath(merged->merged, {}, progress));
  if (r->status != Status::Cancelled) store_->put(StageId::MorphPath, keys_.morphPath, r);
  return r;
}

PipelineOutcome Pipeline::runStep(StageId stage, Progress& progress) {
  auto fail = [&](Status s, const std::string& message) { return PipelineOutcome{s, message, stage}; };
  const auto t = Clock::now();
  const int mapCount = byIndex_ ? 1 : 2;  // by index, B's sphere map is A's
  switch (stage) {
  case StageId::Validate:
    for (int i = 0; i < 2; ++i)
      if (const auto v = validation(i); v->status != Status::Ok) return fail(v->status, v->message);
    break;
  case StageId::Correspondence:
    if (const auto c = correspondence(progress); c->status != Status::Ok) return fail(c->status, "features: " + c->message);
    timings_.emplace_back("features", since(t));
    break;
  case StageId::SphereMap:
  {
    const bool stored[2] = {store_->has(StageId::SphereMap, keys_.sphere[0]), store_->has(StageId::SphereMap, keys_.sphere[1])};
    sphereMaps(progress);
    for (int i = 0; i < mapCount; ++i)
      timings_.emplace_back(i ? "spheremap_b" : "spheremap_a", stored[i] ? 0.0 : sphereMap(i, progress)->totalSeconds);
  }
    for (int i = 0; i < mapCount; ++i)
      if (const auto m = sphereMap(i, progress); m->status != Status::Ok)
        return fail(m->status, (i ? alignedB(progress)->name : inputs_.models[0].mesh->name) + ": " + m->message);
    break;
  case StageId::InterSurfaceMap: {
    const auto m = interSurfaceMap(progress);
    if (m->featureMapUsed || m->lowDistortionUsed) timings_.emplace_back("feature_map", since(t));
    if (m->status != Status::Ok) return fail(m->status, "inter-surface map: " + m->message);
    break;
  }
  case StageId::Merge:
    if (const auto m = merge(progress); m->status != Status::Ok) return fail(m->status, m->message);
    timings_.emplace_back("merge", since(t));
    break;
  case StageId::MorphPath:
    if (const auto p = morphPath(progress)) {
      if (p->status != Status::Ok) return fail(p->status, p->message);
      timings_.emplace_back("path_setup", since(t));
    }
    break;
  default:
    break;
  }
  if (progress.cancelled()) return fail(Status::Cancelled, "cancelled");
  return {};
}

PipelineOutcome Pipeline::run(StageId last, Progress& progress) {
  // Shares of the progress bar, measured on camel -> bear_bis (features 3.3 s, maps 2.2 s, feature map 7 s).
  std::vector<std::pair<StageId, double>> steps = {{StageId::Validate, 0.02}};
  if (featuresOn() && !byIndex_) steps.emplace_back(StageId::Correspondence, 0.25);
  steps.insert(steps.end(), {{StageId::SphereMap, 0.3}, {StageId::InterSurfaceMap, 0.3}, {StageId::Merge, 0.13},
                             {StageId::MorphPath, 0.05}});
  double total = 0;
  for (const auto& s : steps)
    if (s.first <= last) total += s.second;
  double begin = 0;
  for (const auto& [stage, weight] : steps) {
    if (stage > last) break;
    SubProgress sub(progress, begin / total, (begin + weight) / total);
    begin += weight;
    try {
      if (PipelineOutcome o = runStep(stage, sub); o.status != Status::Ok) return o;
      peakMemory_.emplace_back(stageName(stage), peakResidentMegabytes());
    } catch (const Error& e) {
      return PipelineOutcome{e.status(), e.what(), stage};
    } catch (const std::bad_alloc&) {
      return PipelineOutcome{Status::Failed, outOfMemoryMessage(stageName(stage)), stage, true};
    }
  }
  return {};
}

ExportResult exportMorph(const MergedMesh& merged, const ExportOptions& options, Progress& progress,
                         const MorphPath* path) {
  ExportResult r;
  try {
    FrameExportResult written;
    if (options.format == "gltf") {
      std::filesystem::create_directories(options.dir);
      written = writeGltfMorph(merged, (std::filesystem::path(options.dir) / "morph.gltf").string(), progress, path);
    } else {
      written = writeMeshFrames(merged, options.frames, options.dir,
                                options.format == "ply" ? FrameFormat::Ply : FrameFormat::Obj, progress, path);
      if (written.status == Status::Cancelled) r.message = "cancelled while writing frames";
    }
    r.status = written.status;
    r.files = written.files;
    r.quality = written.quality;
    r.pathSeconds = written.pathSeconds;
    r.keyDeviation = written.keyDeviation;
  } catch (const std::filesystem::filesystem_error& e) {
    r.status = Status::Failed;
    r.message = "cannot create " + options.dir + ": " + e.what();
  } catch (const Error& e) {
    r.status = e.status();
    r.message = e.what();
  } catch (const std::bad_alloc&) {
    r.status = Status::Failed;
    r.message = outOfMemoryMessage("export");
    r.outOfMemory = true;
  }
  return r;
}

} // namespace spheremorph::core
