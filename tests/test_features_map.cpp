// The feature-constrained map of B (thesis §3.2.4): exact synthetic maps with known pairs, the
// derivatives Ipopt is given, epsilon limits, the barrier solver against Ipopt, and real pairs of
// CGAL samples (the optimisation itself must halve the distance left by the free rotation).
#include "core/features/feature_correspondence.h"
#include "core/merge/merge_maps.h"
#include "core/merge/merged_check.h"
#include "core/mesh/primitives.h"
#include "core/sphere/certify.h"
#include "core/sphere/sphere_map.h"
#include "test_support.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <atomic>
#include <chrono>
#include <thread>

using namespace spheremorph;
using namespace spheremorph::core;

namespace {

// A valid sphere map made exactly: the normalised icosphere (convex, so projection is fold-free).
MatX3d icosphereMap(const Mesh& ico) { return ico.V.rowwise().normalized(); }

// The largest change of an edge's arc between two maps, in degrees.
double maxArcChangeDeg(const MatX3i& F, const MatX3d& before, const MatX3d& after) {
  double worst = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = F(f, k), j = F(f, (k + 1) % 3);
      worst = std::max(worst, std::abs(angleDeg(after.row(i).transpose(), after.row(j).transpose()) -
                                       angleDeg(before.row(i).transpose(), before.row(j).transpose())));
    }
  return worst;
}

// The vertex of `sphere` nearest to the unit vector p.
int nearestVertex(const MatX3d& sphere, const Eigen::Vector3d& p) {
  Eigen::Index best = 0;
  (sphere.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

// Pairs on one real map that pull six spread vertices 6 degrees away in different directions: the
// pulls disagree, so no rotation meets them and the epsilon band decides how close they come.
FeaturePairs spreadPulls(const MatX3d& sphere) {
  FeaturePairs pairs;
  const int n = static_cast<int>(sphere.rows());
  for (int k = 0; k < 6; ++k) {
    const int b = (k * n) / 6 + 7;
    const Eigen::Vector3d p = sphere.row(b).transpose();
    const Eigen::Vector3d axis = p.cross(Eigen::Vector3d::Unit(k % 3)).normalized();
    const Eigen::Vector3d q = Eigen::AngleAxisd((k % 2 ? 6.0 : -6.0) * M_PI / 180, axis) * p;
    pairs.pairs.push_back({nearestVertex(sphere, q), b, PairOrigin::Manual, true, "pull " + std::to_string(k)});
  }
  return pairs;
}

} // namespace

class TestFeaturesMap : public QObject {
  Q_OBJECT
private slots:
  void derivativesAreExact() {
    const Mesh ico = makeIcosphere(1);
    const MatX3d A = icosphereMap(ico);
    const MatX3d B = A * Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix().transpose();
    FeaturePairs pairs;
    pairs.pairs.push_back({0, 3, PairOrigin::Manual, true, ""});
    pairs.pairs.push_back({5, 9, PairOrigin::Manual, true, ""});
    FeatureMapOptions o;
    o.derivativeTest = true;
    o.preRotate = false;
    const FeatureMapResult r = computeFeatureMap(ico.F, B, A, pairs, o, nullProgress());
    QVERIFY2(r.derivativeTestPassed, "Ipopt's derivative checker found an error in the gradient, Jacobian or Hessian");
  }

  void rotatedMapIsBroughtOntoItsPairs() {
    // B's map is A's rotated by 75 degrees; pairs are known (vertex v of A <-> v of B). Rotations
    // keep every arc, so the optimum puts every pair together; Ipopt must find it on its own.
    const Mesh ico = makeIcosphere(3);
    const MatX3d A = icosphereMap(ico);
    const MatX3d B = A * Eigen::AngleAxisd(1.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix().transpose();
    FeaturePairs pairs;
    for (int v = 0; v < ico.vertexCount(); v += 13) pairs.pairs.push_back({v, v, PairOrigin::Manual, true, ""});
    pairs.pairs.push_back({1, 2, PairOrigin::Auto, false, "disabled: ignored"});
    for (bool preRotate : {false, true}) {
      FeatureMapOptions o;
      o.preRotate = preRotate;
      const FeatureMapResult r = computeFeatureMap(ico.F, B, A, pairs, o, nullProgress());
      QVERIFY2(r.status == Status::Ok, r.message.c_str());
      QCOMPARE(r.pairsUsed, static_cast<int>(pairs.pairs.size()) - 1);
      QVERIFY(r.meanBeforeDeg > 40);
      QVERIFY2(r.maxAfterDeg < 1e-3, r.message.c_str());
      QVERIFY(r.unreachable.empty());
      QVERIFY(r.maxEdgeChangeDeg <= o.epsilonDeg + 1e-6);
      const SphereCertificate c = certifySphereMap(r.sphere, ico.F);
      QVERIFY(c.valid());
      QCOMPARE(r.flipped, 0);
      QVERIFY(std::isnan(r.afterDeg.back()));
    }
  }

  void epsilonLimitsDistortionAndUnreachablePairsAreReported() {
    // Pairs that contradict each other cannot all be met with 0.5 degrees per edge: the result stays
    // valid, honours epsilon, gets closer, and names the pairs it could not bring within 0.5 degrees.
    const Mesh ico = makeIcosphere(2);
    const MatX3d A = icosphereMap(ico);
    FeaturePairs pairs;
    pairs.pairs.push_back({0, 5, PairOrigin::Manual, true, "far"});
    pairs.pairs.push_back({11, 11, PairOrigin::Manual, true, "fixed"});
    pairs.pairs.push_back({3, 3, PairOrigin::Manual, true, "fixed too"});
    FeatureMapOptions o;
    const FeatureMapResult r = computeFeatureMap(ico.F, A, A, pairs, o, nullProgress());
    QVERIFY2(r.status == Status::Ok, r.message.c_str());
    QVERIFY(r.meanAfterDeg < r.meanBeforeDeg);
    QVERIFY2(r.maxEdgeChangeDeg <= o.epsilonDeg + 1e-6, qPrintable(QString::number(r.maxEdgeChangeDeg, 'g', 12) + " " + QString::fromStdString(r.message)));
    QVERIFY(!r.unreachable.empty());
    QVERIFY(std::find(r.unreachable.begin(), r.unreachable.end(), 0) != r.unreachable.end());
    QVERIFY(r.message.find("epsilon") != std::string::npos);
    QVERIFY(certifySphereMap(r.sphere, ico.F).valid());
    // A larger epsilon lets the far pair come closer.
    o.epsilonDeg = 5;
    const FeatureMapResult wide = computeFeatureMap(ico.F, A, A, pairs, o, nullProgress());
    QVERIFY(wide.afterDeg[0] < r.afterDeg[0]);
    QVERIFY(certifySphereMap(wide.sphere, ico.F).valid());
  }

  void badInputIsRejected() {
    const Mesh ico = makeIcosphere(1);
    const MatX3d A = icosphereMap(ico);
    FeaturePairs pairs;
    pairs.pairs.push_back({0, 999, PairOrigin::Manual, true, ""});
    QCOMPARE(computeFeatureMap(ico.F, A, A, pairs, {}, nullProgress()).status, Status::BadInput);
    MatX3d folded = A;
    folded.col(0) *= -1;  // a mirrored map: every face flipped
    pairs.pairs[0].b = 1;
    QCOMPARE(computeFeatureMap(ico.F, folded, A, pairs, {}, nullProgress()).status, Status::BadInput);
    FlagProgress cancel;
    cancel.cancel();
    QCOMPARE(computeFeatureMap(ico.F, A, A, pairs, {}, cancel).status, Status::Cancelled);
  }

  void barrierAgreesWithIpoptOnARealMap() {
    // The same constrained problem on a real map (hand, 2390 faces), solved by both optimisers:
    // the barrier path stops at mu = 1e-9, so its objective is within #constraints x mu (about
    // 1e-5) of the optimum; Ipopt is converged to 1e-7. Both must certify and honour epsilon.
    const Mesh hand = test::loadSample("hand.off");
    const SphereMapResult map = computeSphereMap(hand, {}, nullProgress());
    QVERIFY2(map.status == Status::Ok, map.message.c_str());
    const FeaturePairs pairs = spreadPulls(map.sphere);
    FeatureMapOptions o;
    o.preRotate = false;
    o.solver = FeatureMapSolver::Barrier;
    const FeatureMapResult bar = computeFeatureMap(hand.F, map.sphere, map.sphere, pairs, o, nullProgress());
    o.solver = FeatureMapSolver::Ipopt;
    o.maxIterations = 300;
    const FeatureMapResult ipo = computeFeatureMap(hand.F, map.sphere, map.sphere, pairs, o, nullProgress());
    qInfo("barrier: objective %.9g, mean %.4f max %.4f deg, %d steps, %.2f s; Ipopt: objective %.9g, mean %.4f max %.4f deg, "
          "%d iterations, %.2f s",
          bar.objective, bar.meanAfterDeg, bar.maxAfterDeg, bar.iterations, bar.seconds, ipo.objective, ipo.meanAfterDeg,
          ipo.maxAfterDeg, ipo.iterations, ipo.seconds);
    qInfo("largest arc change: barrier %.9f deg, Ipopt %.9f deg (epsilon %.1f)", maxArcChangeDeg(hand.F, map.sphere, bar.sphere),
          maxArcChangeDeg(hand.F, map.sphere, ipo.sphere), o.epsilonDeg);
    for (const FeatureMapResult* r : {&bar, &ipo}) {
      QVERIFY2(r->status == Status::Ok, r->message.c_str());
      QVERIFY2(r->converged, r->message.c_str());
      QVERIFY(certifySphereMap(r->sphere, hand.F).valid());
      QVERIFY(r->meanAfterDeg < 0.5 * r->meanBeforeDeg);
    }
    // The barrier iterates never leave the band; Ipopt may overshoot it by its constraint tolerance.
    QVERIFY(maxArcChangeDeg(hand.F, map.sphere, bar.sphere) <= o.epsilonDeg);
    QVERIFY2(bar.objective <= ipo.objective + 2e-5, qPrintable(QString::number(bar.objective - ipo.objective, 'g', 6)));
    QVERIFY2(std::abs(bar.meanAfterDeg - ipo.meanAfterDeg) < 0.05, bar.message.c_str());
  }

  void optimisationHalvesWhatTheRotationLeavesOnARealPair() {
    // cow -> bull as the morph runs it: B aligned to A, both mapped, then B's map optimised. The
    // free rigid rotation alone must not be what halves the distance: the optimisation has to
    // halve the mean left after the rotation, keep the map fold-free (exact), honour epsilon, and
    // the merged mesh of the two maps must be valid.
    const Mesh a = test::loadSample("cow.off"), b0 = test::loadSample("bull.off");
    FeatureCorrespondenceOptions o;
    const FeatureCorrespondenceResult corr = computeFeatureCorrespondence(a, b0, o, nullProgress());
    QVERIFY2(corr.status == Status::Ok, corr.message.c_str());
    QVERIFY(corr.pairs.pairs.size() >= 3);
    const Mesh b = transformedMesh(b0, corr.bTransform);
    const SphereMapResult sa = computeSphereMap(a, {}, nullProgress());
    const SphereMapResult sb = computeSphereMap(b, {}, nullProgress());
    QVERIFY2(sa.status == Status::Ok && sb.status == Status::Ok, (sa.message + " / " + sb.message).c_str());
    const FeatureMapResult r = computeFeatureCorrespondenceMap(b.F, sa.sphere, sb.sphere, corr.pairs, o, nullProgress());
    qInfo("%d pairs: mean %.3f deg (max %.3f) on the input maps, %.3f (max %.3f) after the rotation, %.3f (max %.3f) "
          "optimised; %d steps, %.2f s",
          r.pairsUsed, r.meanBeforeDeg, r.maxBeforeDeg, r.meanStartDeg, r.maxStartDeg, r.meanAfterDeg, r.maxAfterDeg,
          r.iterations, r.seconds);
    QVERIFY2(r.status == Status::Ok, r.message.c_str());
    QVERIFY(r.meanStartDeg > 1.0);  // the rotation leaves real work to do
    QVERIFY2(r.meanAfterDeg <= 0.5 * r.meanStartDeg, r.message.c_str());
    QVERIFY(certifySphereMap(r.sphere, b.F).valid());
    QVERIFY(maxArcChangeDeg(b.F, sb.sphere, r.sphere) <= o.epsilonDeg);
    const MergeResult merged = mergeSphereMaps(a, sa.sphere, b, r.sphere, {}, nullProgress());
    QVERIFY2(merged.status == Status::Ok, merged.message.c_str());
    const std::string problem = mergedMeshProblem(merged.merged.F, merged.merged.vertexCount());
    QVERIFY2(problem.empty(), problem.c_str());
    const Json report = featureMapReportJson(r, corr.pairs, o.epsilonDeg);
    QCOMPARE(report.at("flipped").get<double>(), 0.0);
    QCOMPARE(report.at("mean_angle_rotated_deg").get<double>(), r.meanStartDeg);
  }

  void manualPairsEndWithinHalfADegreeOrAreReported() {
    // Manual pairs only, on a real map: every pair ends within 0.5 degrees, or it is listed as
    // unreachable (and the message names epsilon). With a wide epsilon all are reached.
    const Mesh hand = test::loadSample("hand.off");
    const SphereMapResult map = computeSphereMap(hand, {}, nullProgress());
    QVERIFY2(map.status == Status::Ok, map.message.c_str());
    const FeaturePairs pairs = spreadPulls(map.sphere);
    for (double eps : {0.5, 5.0}) {
      FeatureMapOptions o;
      o.epsilonDeg = eps;
      const FeatureMapResult r = computeFeatureMap(hand.F, map.sphere, map.sphere, pairs, o, nullProgress());
      QVERIFY2(r.status == Status::Ok, r.message.c_str());
      QVERIFY(certifySphereMap(r.sphere, hand.F).valid());
      QVERIFY(maxArcChangeDeg(hand.F, map.sphere, r.sphere) <= eps);
      for (std::size_t i = 0; i < pairs.pairs.size(); ++i) {
        const bool listed = std::find(r.unreachable.begin(), r.unreachable.end(), static_cast<int>(i)) != r.unreachable.end();
        QVERIFY2(r.afterDeg[i] <= 0.5 || listed, qPrintable(QString("pair %1 ends %2 deg apart, not reported").arg(i).arg(r.afterDeg[i])));
        QCOMPARE(listed, r.afterDeg[i] > 0.5);
      }
      if (!r.unreachable.empty()) QVERIFY(r.message.find("epsilon") != std::string::npos);
      if (eps == 5.0) QVERIFY2(r.unreachable.empty() && r.maxAfterDeg <= 0.5, r.message.c_str());
    }
  }

  void cancelStopsTheBarrierSolverPromptly() {
    // Cancel from another thread while the barrier solver runs on a ~20k-face model: it must
    // return Cancelled within 0.5 s of the request (test::withinCancelBound: asserted in release;
    // under the sanitizers one Newton step alone takes 0.2-0.3 s, twenty times release). The
    // request comes 0.3 s in: idle, the whole release solve takes under 1.5 s.
    const Mesh camel = test::loadSample("camel.off");
    const SphereMapResult map = computeSphereMap(camel, {}, nullProgress());
    QVERIFY2(map.status == Status::Ok, map.message.c_str());
    const FeaturePairs pairs = spreadPulls(map.sphere);
    FlagProgress progress;
    std::atomic<double> cancelledAt{0};
    std::thread canceller([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      cancelledAt = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
      progress.cancel();
    });
    const FeatureMapResult r = computeFeatureMap(camel.F, map.sphere, map.sphere, pairs, {}, progress);
    const double returned = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    canceller.join();
    QCOMPARE(r.status, Status::Cancelled);
    qInfo("cancel latency %.3f s", returned - cancelledAt.load());
    QVERIFY2(test::withinCancelBound(returned - cancelledAt.load()), qPrintable(QString::number(returned - cancelledAt.load())));
  }
};

QTEST_GUILESS_MAIN(TestFeaturesMap)
#include "test_features_map.moc"
