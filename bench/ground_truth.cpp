// Ground-truth correspondence benchmark (issue 13): for each model A, B = A remeshed, bent and
// twisted (core/mesh/ground_truth.h), so the true map is known at every B vertex. Runs the
// pipeline through the merge with automatic features (alone and with 10 given pairs), with no
// pairs, and with 3 and 10 pairs taken from the truth, for the low-distortion and the thesis
// map; prints the mean map error at B's vertices / √area(A), the map distortion (METRICS.md),
// the same distortion measured on B's faces alone for the result and for the truth, the largest
// pair angle and the time.
//   bench_ground_truth [MODEL.off ...]   (default: cow, camel, dino, triceratops from the data dir)
#include "core/io/load_mesh.h"
#include "core/mesh/ground_truth.h"
#include "core/morph/map_distortion.h"
#include "core/pipeline/pipeline.h"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace spheremorph::core;

namespace {

// The truth's landmark pairs as manual feature pairs.
FeaturePairs truthPairs(const Mesh& a, const GroundTruthPair& t, int count) {
  FeaturePairs pairs;
  for (const auto& [va, vb] : groundTruthPairs(a, t, count))
    pairs.pairs.push_back({va, vb, PairOrigin::Manual, true, "truth " + std::to_string(pairs.pairs.size() + 1)});
  return pairs;
}

void runCase(const Mesh& a, const GroundTruthPair& t, const char* label, bool features, int given, InterSurfaceMethod map) {
  PipelineInputs in;
  in.models[0] = pipelineModel(std::make_shared<const Mesh>(a));
  in.models[1] = pipelineModel(std::make_shared<const Mesh>(t.b));
  in.options.features = features;
  in.options.map = map;
  in.givenPairs = truthPairs(a, t, given);
  const auto t0 = std::chrono::steady_clock::now();
  Pipeline p(in, std::make_shared<PipelineStore>());
  const PipelineOutcome o = p.run(StageId::Merge, nullProgress());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (o.status != Status::Ok) {
    std::printf("| %s | %s | %d | failed: %s |\n", a.name.c_str(), label, given, o.message.c_str());
    return;
  }
  const MergedMesh& m = p.merge(nullProgress())->merged;
  MatX3d onA(t.b.vertexCount(), 3);
  for (int v = 0; v < t.b.vertexCount(); ++v) onA.row(v) = m.VA.row(m.bVertexToMerged[v]);
  const MapDistortion d = measureMapDistortion(m.VA, m.VB, m.F);
  // The same measure on B's own faces alone (each B vertex where the map puts it on A, linear
  // across the face), against the truth's: how much of the merged figure the overlay adds.
  MatX3d truth(t.b.vertexCount(), 3);
  for (int v = 0; v < t.b.vertexCount(); ++v) truth.row(v) = t.source(a, v).transpose();
  const double onB = measureMapDistortion(onA, t.b.V, t.b.F).mean, truthOnB = measureMapDistortion(truth, t.b.V, t.b.F).mean;
  double worst = 0;  // over the pairs held exact (automatic ones are let go)
  const auto inter = p.interSurfaceMap(nullProgress());
  for (std::size_t i = 0; i < inter->lowDistortion.pairAngleRad.size(); ++i)
    if (inter->pairs.pairs[i].origin == PairOrigin::Manual && !std::isnan(inter->lowDistortion.pairAngleRad[i]))
      worst = std::max(worst, inter->lowDistortion.pairAngleRad[i]);
  const std::string angle = inter->lowDistortionUsed && given > 0 ? std::to_string(worst) : "–";
  std::printf("| %s | %s | %d | %.4f | %.2f / %.2f | %.2f / %.2f | %s | %.1f |\n", a.name.c_str(), label, given,
              groundTruthError(a, t, onA), d.mean, d.p95, onB, truthOnB, angle.c_str(), seconds);
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::string> models;
  for (int i = 1; i < argc; ++i) models.push_back(argv[i]);
  if (models.empty())
    for (const char* name : {"cow", "camel", "dino", "triceratops"}) models.push_back(std::string(SPHEREMORPH_DATA_DIR) + "/" + name + ".off");
  std::printf("| model | map | given pairs | map error / √area | distortion mean / p95 | on B's faces: mean / truth's | max given-pair angle rad | s |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const std::string& path : models) {
    const Mesh a = loadMesh(path).mesh;
    const GroundTruthPair t = makeGroundTruthPair(a);
    for (int given : {0, 10}) runCase(a, t, "low-distortion, auto features", true, given, InterSurfaceMethod::LowDistortion);
    for (int given : {0, 3, 10}) runCase(a, t, "low-distortion", false, given, InterSurfaceMethod::LowDistortion);
    runCase(a, t, "thesis, auto features", true, 0, InterSurfaceMethod::Thesis);
    runCase(a, t, "thesis", false, 10, InterSurfaceMethod::Thesis);
  }
  return 0;
}
