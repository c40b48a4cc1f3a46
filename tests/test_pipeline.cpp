// core/pipeline: stage keys follow exactly the inputs each stage used, a changed input recomputes
// only the stages downstream of it (the others are the same stored objects), a reused result equals
// a fresh run's bit for bit, and failures and cancels stop the run at their stage.
#include "core/pipeline/pipeline.h"
#include "support/test_support.h"

#include <Eigen/Geometry>
#include <cmath>

#include <QtTest>

using namespace spheremorph::core;
using namespace spheremorph::test;

namespace {

PipelineInputs handCactus(bool features) {
  PipelineInputs in;
  in.models[0] = pipelineModel(std::make_shared<const Mesh>(loadSample("hand.off")));
  in.models[1] = pipelineModel(std::make_shared<const Mesh>(loadSample("cactus.off")));
  in.options.features = features;
  in.givenPairs.pairs = {FeaturePair{10, 40, PairOrigin::Manual, true, "one"}, FeaturePair{500, 600, PairOrigin::Manual, true, "two"}};
  in.options.featureEpsilonDeg = 15;
  return in;
}

// Inputs with the default options that morph `a` into `b`.
PipelineInputs inputsOf(const Mesh& a, const Mesh& b) {
  PipelineInputs in;
  in.models[0] = pipelineModel(std::make_shared<const Mesh>(a));
  in.models[1] = pipelineModel(std::make_shared<const Mesh>(b));
  return in;
}

// Runs `in` on `store` through the merge and requires success.
Pipeline runThroughMerge(const PipelineInputs& in, const std::shared_ptr<PipelineStore>& store) {
  Pipeline p(in, store);
  const PipelineOutcome o = p.run(StageId::Merge, nullProgress());
  if (o.status != Status::Ok) qFatal("pipeline failed at %s: %s", stageName(o.stage), o.message.c_str());
  return p;
}

} // namespace

class TestPipeline : public QObject {
  Q_OBJECT
private slots:
  void defaultsRunFeatures() {
    const PipelineOptions o;
    QVERIFY(o.features);
    QVERIFY(o.autoPairs);
    QCOMPARE(o.featureEpsilonDeg, 0.5);
    QCOMPARE(o.featureSolver, FeatureMapSolver::Barrier);
  }

  void keysFollowInputs() {
    const PipelineInputs base = handCactus(true);
    const StageKeys k = stageKeys(base);
    QCOMPARE(stageKeys(base), k);  // deterministic

    PipelineInputs eps = base;  // the thesis map's ε: the inter-surface map and what follows
    eps.options.map = InterSurfaceMethod::Thesis;
    const StageKeys kt = stageKeys(eps);
    eps.options.featureEpsilonDeg = 5;
    const StageKeys ke = stageKeys(eps);
    QVERIFY(kt.interSurface != k.interSurface && kt.interSurface != ke.interSurface);
    QCOMPARE(ke.correspondence, k.correspondence);
    QCOMPARE(ke.sphere[0], k.sphere[0]);
    QCOMPARE(ke.sphere[1], k.sphere[1]);
    QVERIFY(ke.interSurface != k.interSurface);
    QVERIFY(ke.merge != k.merge);
    QVERIFY(ke.morphPath != k.morphPath);

    PipelineInputs edited = base;  // an edited pair: the pairs and what follows, not the alignment
    edited.editedPairs = base.givenPairs;
    edited.editedPairs->pairs[0].b = 41;
    const StageKeys kp = stageKeys(edited);
    QCOMPARE(kp.correspondence, k.correspondence);
    QCOMPARE(kp.sphere[1], k.sphere[1]);
    QVERIFY(kp.pairs != k.pairs);
    QVERIFY(kp.interSurface != k.interSurface);
    QVERIFY(kp.merge != k.merge);
    PipelineInputs disabled = edited;  // switching a pair off is an edit too
    disabled.editedPairs->pairs[1].enabled = false;
    QVERIFY(stageKeys(disabled).merge != kp.merge);

    PipelineInputs solver = base;  // the thesis map's solver: its inter-surface map, not the default one
    solver.options.featureSolver = FeatureMapSolver::Ipopt;
    QCOMPARE(stageKeys(solver).interSurface, k.interSurface);
    solver.options.map = InterSurfaceMethod::Thesis;
    QCOMPARE(stageKeys(solver).sphere[1], k.sphere[1]);
    QVERIFY(stageKeys(solver).interSurface != kt.interSurface);

    PipelineInputs init = base;  // the initial map: both sphere maps and what follows
    init.options.initialMap = InitialMapMethod::Thermal;
    QCOMPARE(stageKeys(init).correspondence, k.correspondence);
    QVERIFY(stageKeys(init).sphere[0] != k.sphere[0]);
    QVERIFY(stageKeys(init).merge != k.merge);

    PipelineInputs other = base;  // a new model B: everything of B and after, nothing of A alone
    other.models[1] = pipelineModel(std::make_shared<const Mesh>(loadSample("cow.off")));
    const StageKeys ko = stageKeys(other);
    QCOMPARE(ko.analysis[0], k.analysis[0]);
    QCOMPARE(ko.sphere[0], k.sphere[0]);
    QVERIFY(ko.analysis[1] != k.analysis[1]);
    QVERIFY(ko.correspondence != k.correspondence);
    QVERIFY(ko.sphere[1] != k.sphere[1]);
    QVERIFY(ko.merge != k.merge);

    PipelineInputs off = base;  // features off: no analysis, B mapped as loaded
    off.options.features = false;
    const StageKeys kf = stageKeys(off);
    QCOMPARE(kf.correspondence, StageKey(0));
    QCOMPARE(kf.alignedB, k.model[1]);
    QCOMPARE(kf.sphere[0], k.sphere[0]);
    QVERIFY(kf.sphere[1] != k.sphere[1]);
    QVERIFY(kf.merge != k.merge);
  }

  void recomputesOnlyWhatChanged() {
    auto store = std::make_shared<PipelineStore>();
    PipelineInputs in = handCactus(false);
    Pipeline first = runThroughMerge(in, store);
    const auto sa = first.sphereMap(0, nullProgress()), sb = first.sphereMap(1, nullProgress());
    const auto inter = first.interSurfaceMap(nullProgress());
    const auto merged = first.merge(nullProgress());
    QVERIFY(inter->lowDistortionUsed);
    QCOMPARE(inter->lowDistortion.pairsUsed, 2);

    // ε tunes only the thesis's map: the low-distortion one is not recomputed for it.
    in.options.featureEpsilonDeg = 5;
    QCOMPARE(stageKeys(in).interSurface, first.keys().interSurface);
    in.options.map = InterSurfaceMethod::Thesis;
    Pipeline second = runThroughMerge(in, store);
    QCOMPARE(second.sphereMap(0, nullProgress()).get(), sa.get());  // not recomputed
    QCOMPARE(second.sphereMap(1, nullProgress()).get(), sb.get());
    QVERIFY(second.interSurfaceMap(nullProgress()).get() != inter.get());
    QVERIFY(second.merge(nullProgress()).get() != merged.get());
    // Only the stages that ran report a time: the two maps came from the store.
    for (const auto& [name, seconds] : second.timings())
      if (name == "spheremap_a" || name == "spheremap_b") QCOMPARE(seconds, 0.0);

    // The result reused from the store equals a fresh run's bit for bit.
    const auto fresh = runThroughMerge(in, std::make_shared<PipelineStore>()).merge(nullProgress());
    const MergedMesh& x = second.merge(nullProgress())->merged;
    QVERIFY(x.F == fresh->merged.F);
    QVERIFY(x.VA == fresh->merged.VA);
    QVERIFY(x.VB == fresh->merged.VB);

    in.options.map = InterSurfaceMethod::LowDistortion;  // back: the first results are still stored
    Pipeline third = runThroughMerge(in, store);
    QCOMPARE(third.merge(nullProgress()).get(), merged.get());

    // Without any pair the thesis's map leaves B's own map; the low-distortion one still lowers
    // the distortion, on certified maps.
    in.givenPairs.pairs.clear();
    in.options.map = InterSurfaceMethod::Thesis;
    Pipeline plain = runThroughMerge(in, store);
    QVERIFY(!plain.interSurfaceMap(nullProgress())->featureMapUsed);
    QVERIFY(plain.interSurfaceMap(nullProgress())->sphereB == sb->sphere);
    in.options.map = InterSurfaceMethod::LowDistortion;
    Pipeline unpaired = runThroughMerge(in, store);
    const auto low = unpaired.interSurfaceMap(nullProgress());
    QVERIFY(low->lowDistortionUsed);
    QCOMPARE(low->lowDistortion.pairsUsed, 0);
    QCOMPARE(low->lowDistortion.flipped + low->lowDistortion.degenerate, 0);
    QVERIFY(low->lowDistortion.energyEnd < low->lowDistortion.energyStart);
  }

  // Two poses of one mesh (the hand bent, the same faces) morph vertex by vertex: the merged mesh
  // is the mesh itself and every vertex of A goes to the same vertex of B. --same-mesh map, or a
  // given pair of two different vertices, takes the map instead.
  void sameFacesMorphVertexByVertex() {
    const Mesh hand = loadSample("hand.off");
    Mesh bent = hand;
    const double length = bent.V.col(0).maxCoeff() - bent.V.col(0).minCoeff();
    for (Eigen::Index i = 0; i < bent.V.rows(); ++i) {
      const double angle = 0.6 * bent.V(i, 0) / length, r = bent.V(i, 1) - length;
      bent.V(i, 0) = -r * std::sin(angle);
      bent.V(i, 1) = length + r * std::cos(angle);
    }
    PipelineInputs in = inputsOf(hand, bent);
    auto store = std::make_shared<PipelineStore>();
    Pipeline p = runThroughMerge(in, store);
    QVERIFY(p.byIndex());
    QVERIFY(p.interSurfaceMap(nullProgress())->byIndex);
    // B's sphere map is A's, and the features' correspondence is not needed for the morph.
    QCOMPARE(p.sphereMap(1, nullProgress()).get(), p.sphereMap(0, nullProgress()).get());
    QCOMPARE(p.keys().sphere[1], p.keys().sphere[0]);
    for (const auto& [stage, seconds] : p.timings()) QVERIFY2(stage != "spheremap_b" && stage != "features", stage.c_str());
    QVERIFY(!store->has(StageId::Correspondence, p.keys().correspondence));
    const MergedMesh& m = p.merge(nullProgress())->merged;
    QCOMPARE(m.faceCount(), hand.faceCount());
    QCOMPARE(m.vertexCount(), hand.vertexCount());
    QCOMPARE(m.intersections, 0);
    const auto b = p.alignedB(nullProgress());
    for (int v = 0; v < hand.vertexCount(); ++v) {
      const int merged = m.aVertexToMerged[static_cast<std::size_t>(v)];
      QCOMPARE(m.bVertexToMerged[static_cast<std::size_t>(v)], merged);
      QCOMPARE((m.VA.row(merged) - hand.V.row(v)).norm(), 0.0);
      QCOMPARE((m.VB.row(merged) - b->V.row(v)).norm(), 0.0);
    }

    PipelineInputs mapped = in;
    mapped.options.sameMeshByIndex = false;
    QVERIFY(stageKeys(mapped).merge != p.keys().merge);
    Pipeline pm = runThroughMerge(mapped, store);
    QVERIFY(!pm.interSurfaceMap(nullProgress())->byIndex);
    QVERIFY(pm.merge(nullProgress())->merged.faceCount() > hand.faceCount());

    PipelineInputs paired = in;
    paired.givenPairs.pairs = {FeaturePair{10, 40, PairOrigin::Manual, true, "other"}};
    Pipeline pp = runThroughMerge(paired, store);
    QVERIFY(!pp.interSurfaceMap(nullProgress())->byIndex);
    paired.givenPairs.pairs[0].b = 10;  // a pair of a vertex with itself agrees with the index
    QVERIFY(runThroughMerge(paired, store).interSurfaceMap(nullProgress())->byIndex);
  }

  // By index, B is aligned to A by a least-squares fit of its vertices onto A's: a turned, scaled
  // and moved copy lands back on A exactly. With features off B stays where it is.
  void aMovedCopyIsAlignedByIndex() {
    const Mesh hand = loadSample("hand.off");
    const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
    Mesh moved = hand;
    for (Eigen::Index i = 0; i < moved.V.rows(); ++i)
      moved.V.row(i) = (2.0 * R * hand.V.row(i).transpose() + Eigen::Vector3d(3, -1, 2)).transpose();
    PipelineInputs in = inputsOf(hand, moved);
    auto store = std::make_shared<PipelineStore>();
    Pipeline p = runThroughMerge(in, store);
    QVERIFY(p.byIndex());
    const double diagonal = (hand.V.colwise().maxCoeff() - hand.V.colwise().minCoeff()).norm();
    const double error = (p.alignedB(nullProgress())->V - hand.V).cwiseAbs().maxCoeff();
    QVERIFY2(error <= 1e-9 * diagonal, qPrintable(QString::number(error / diagonal)));
    const MergedMesh& m = p.merge(nullProgress())->merged;
    QVERIFY((m.VB - m.VA).cwiseAbs().maxCoeff() <= 1e-9 * diagonal);

    in.options.features = false;
    Pipeline fixed = runThroughMerge(in, store);
    QVERIFY(fixed.byIndex());
    QCOMPARE((fixed.alignedB(nullProgress())->V - moved.V).norm(), 0.0);
  }

  void failureStopsAtItsStage() {
    PipelineInputs in = handCactus(false);
    in.models[1] = pipelineModel(std::make_shared<const Mesh>(loadSample("elk.off")));
    auto store = std::make_shared<PipelineStore>();
    Pipeline p(in, store);
    const PipelineOutcome o = p.run(StageId::Merge, nullProgress());
    QCOMPARE(o.status, Status::BadInput);
    QCOMPARE(o.stage, StageId::Validate);
    QVERIFY2(QString::fromStdString(o.message).contains("genus"), o.message.c_str());
    QVERIFY(!store->has(StageId::SphereMap, p.keys().sphere[0]));
  }

  void cancelStoresNothing() {
    const PipelineInputs in = handCactus(true);
    auto store = std::make_shared<PipelineStore>();
    FlagProgress cancelled;
    cancelled.cancel();
    Pipeline p(in, store);
    const PipelineOutcome o = p.run(StageId::Merge, cancelled);
    QCOMPARE(o.status, Status::Cancelled);
    for (int i = 0; i < 2; ++i) QVERIFY(!store->has(StageId::Analysis, p.keys().analysis[i]));
    QVERIFY(!store->has(StageId::Correspondence, p.keys().correspondence));
    QVERIFY(!store->has(StageId::SphereMap, p.keys().sphere[0]));
  }
};

QTEST_GUILESS_MAIN(TestPipeline)
#include "test_pipeline.moc"
