// Issue 13's ground truth: B = hand remeshed, bent and twisted (core/mesh/ground_truth), so the
// true map is known at every B vertex. The pipeline's low-distortion map must find it within
// bounds measured on this machine with a margin (build/bench/bench_ground_truth hand.off:
// 0.027 / 0.012 of √area without pairs / with 10, distortion mean 1.18 / 1.27); the given pairs
// stay exact; the thesis map (0.041 with 10 pairs) is the comparison.
#include "core/mesh/ground_truth.h"
#include "core/morph/map_distortion.h"
#include "core/pipeline/pipeline.h"
#include "support/test_support.h"

#include <QtTest>

using namespace spheremorph::core;

namespace {

struct Outcome {
  double error = 0;       // mean map error at B's vertices / √area(A)
  double distortion = 0;  // mean, METRICS.md
  double worstPairRad = 0;
};

Outcome morphTruth(const Mesh& a, const GroundTruthPair& t, int given, InterSurfaceMethod map) {
  PipelineInputs in;
  in.models[0] = pipelineModel(std::make_shared<const Mesh>(a));
  in.models[1] = pipelineModel(std::make_shared<const Mesh>(t.b));
  in.options.features = false;
  in.options.map = map;
  for (const auto& [va, vb] : groundTruthPairs(a, t, given)) in.givenPairs.pairs.push_back({va, vb, PairOrigin::Manual, true, ""});
  Pipeline p(in, std::make_shared<PipelineStore>());
  const PipelineOutcome o = p.run(StageId::Merge, nullProgress());
  if (o.status != Status::Ok) qFatal("%s", o.message.c_str());
  const MergedMesh& m = p.merge(nullProgress())->merged;
  MatX3d onA(t.b.vertexCount(), 3);
  for (int v = 0; v < t.b.vertexCount(); ++v) onA.row(v) = m.VA.row(m.bVertexToMerged[v]);
  Outcome r{groundTruthError(a, t, onA), measureMapDistortion(m.VA, m.VB, m.F).mean, 0};
  for (double angle : p.interSurfaceMap(nullProgress())->lowDistortion.pairAngleRad) r.worstPairRad = std::max(r.worstPairRad, angle);
  return r;
}

} // namespace

class TestGroundTruthMap : public QObject {
  Q_OBJECT
private slots:
  void truthIsRecorded() {
    // Before the deformation every B vertex sits on its source: the bend and twist move them, and
    // groundTruthError of the sources themselves is 0.
    const Mesh a = spheremorph::test::loadSample("hand.off");
    const GroundTruthPair t = makeGroundTruthPair(a);
    QVERIFY(t.b.vertexCount() > 100 && t.b.vertexCount() != a.vertexCount());
    MatX3d sources(t.b.vertexCount(), 3);
    for (int v = 0; v < t.b.vertexCount(); ++v) {
      QVERIFY(std::abs(t.sourceBary.row(v).sum() - 1) < 1e-9 && t.sourceBary.row(v).minCoeff() >= -1e-9);
      sources.row(v) = t.source(a, v).transpose();
    }
    QCOMPARE(groundTruthError(a, t, sources), 0.0);
    QVERIFY((sources - t.b.V).rowwise().norm().maxCoeff() > 0.05 * boundingBoxDiagonal(a.V));  // really deformed
  }

  void lowDistortionMapFindsTheTruth() {
    const Mesh a = spheremorph::test::loadSample("hand.off");
    const GroundTruthPair t = makeGroundTruthPair(a);
    const Outcome none = morphTruth(a, t, 0, InterSurfaceMethod::LowDistortion);
    const Outcome ten = morphTruth(a, t, 10, InterSurfaceMethod::LowDistortion);
    const Outcome thesis = morphTruth(a, t, 10, InterSurfaceMethod::Thesis);
    qInfo("map error / sqrt(area): %.4f without pairs, %.4f with 10 (thesis map %.4f); distortion %.2f / %.2f (thesis %.2f)",
          none.error, ten.error, thesis.error, none.distortion, ten.distortion, thesis.distortion);
    QVERIFY(none.error <= 0.04);
    QVERIFY(ten.error <= 0.02);
    QVERIFY(ten.distortion <= 1.5);
    QVERIFY(ten.worstPairRad <= 1e-9);  // the given pairs stay exact
  }
};

QTEST_MAIN(TestGroundTruthMap)
#include "test_ground_truth_map.moc"
