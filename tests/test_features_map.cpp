// The feature-constrained map of B (thesis §3.2.4): exact synthetic maps with known pairs, the
// derivatives Ipopt is given, epsilon limits, and a real pair of CGAL samples.
#include "core/features/feature_correspondence.h"
#include "core/mesh/primitives.h"
#include "core/sphere/certify.h"
#include "core/sphere/sphere_map.h"
#include "test_support.h"

#include <Eigen/Geometry>
#include <QtTest>

using namespace spheremorph;
using namespace spheremorph::core;

namespace {

// A valid sphere map made exactly: the normalised icosphere (convex, so projection is fold-free).
MatX3d icosphereMap(const Mesh& ico) { return ico.V.rowwise().normalized(); }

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

  void realQuadrupedsGetCloserAndStayFoldFree() {
    const Mesh a = test::loadSample("cow.off"), b = test::loadSample("triceratops.off");
    FeatureCorrespondenceOptions o;
    const FeatureCorrespondenceResult corr = computeFeatureCorrespondence(a, b, o, nullProgress());
    QVERIFY2(corr.status == Status::Ok, corr.message.c_str());
    QVERIFY(corr.pairs.pairs.size() >= 3);
    const SphereMapResult sa = computeSphereMap(a, {}, nullProgress());
    const SphereMapResult sb = computeSphereMap(b, {}, nullProgress());
    QVERIFY2(sa.status == Status::Ok && sb.status == Status::Ok, (sa.message + " / " + sb.message).c_str());
    o.map.maxIterations = 60;
    const FeatureMapResult r = computeFeatureCorrespondenceMap(b.F, sa.sphere, sb.sphere, corr.pairs, o, nullProgress());
    QVERIFY2(r.status == Status::Ok, r.message.c_str());
    QVERIFY2(r.meanAfterDeg <= 0.5 * r.meanBeforeDeg, r.message.c_str());
    QVERIFY(r.maxEdgeChangeDeg <= o.epsilonDeg + 1e-4);
    QVERIFY(certifySphereMap(r.sphere, b.F).valid());
    const Json report = featureMapReportJson(r, corr.pairs, o.epsilonDeg);
    QCOMPARE(report.at("flipped").asNumber(), 0.0);
    QVERIFY(report.at("mean_angle_after_deg").asNumber() < report.at("mean_angle_before_deg").asNumber());
  }
};

QTEST_GUILESS_MAIN(TestFeaturesMap)
#include "test_features_map.moc"
