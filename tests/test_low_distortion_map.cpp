// core/features/low_distortion_map (issue 13): the symmetric Dirichlet terms' derivatives, and on
// real meshes (hand -> cactus) every enabled pair exact to 1e-9 rad on maps certified fold-free,
// a lower energy than the start, the same result on 1 and 2 threads, bad pairs refused with the
// pair named, and a cancel that returns promptly without a result.
#include "core/features/low_distortion_map.h"
#include "core/features/symmetric_dirichlet.h"
#include "core/sphere/certify.h"
#include "core/sphere/sphere_map.h"
#include "support/test_support.h"

#include <QtTest>

#include <Eigen/Eigenvalues>

#include <chrono>
#include <random>

using namespace spheremorph::core;
using namespace spheremorph::test;
namespace test = spheremorph::test;

namespace {

// Central differences of `value` at x (9 entries) against `gradient`: the largest relative error.
template <class F>
double gradientError(F value, const Eigen::Matrix<double, 9, 1>& x, const Eigen::Matrix<double, 9, 1>& gradient) {
  double worst = 0;
  for (int i = 0; i < 9; ++i) {
    Eigen::Matrix<double, 9, 1> p = x, m = x;
    p(i) += 1e-7;
    m(i) -= 1e-7;
    const double fd = (value(p) - value(m)) / 2e-7;
    worst = std::max(worst, std::abs(fd - gradient(i)) / std::max(1.0, std::abs(gradient(i))));
  }
  return worst;
}

Eigen::Vector3d corner(const Eigen::Matrix<double, 9, 1>& x, int i) { return x.segment<3>(3 * i); }

// A cancel after `after` polls; remembers when it first answered yes.
class CancelAfter : public Progress {
public:
  explicit CancelAfter(int after) : left_(after) {}
  [[nodiscard]] bool cancelled() const override {
    if (--left_ >= 0) return false;
    if (left_ == -1) at = std::chrono::steady_clock::now();
    return true;
  }
  mutable std::chrono::steady_clock::time_point at;

private:
  mutable int left_;
};

struct HandCactus {
  Mesh a = loadSample("hand.off"), b = loadSample("cactus.off");
  MatX3d sa, sb;
  FeaturePairs pairs;
  HandCactus() {
    sa = computeSphereMap(a, {}, nullProgress()).sphere;
    sb = computeSphereMap(b, {}, nullProgress()).sphere;
    pairs.pairs = {FeaturePair{10, 40, PairOrigin::Manual, true, "one"}, FeaturePair{500, 600, PairOrigin::Manual, true, "two"},
                   FeaturePair{900, 300, PairOrigin::Auto, true, "three"}, FeaturePair{1, 2, PairOrigin::Manual, false, "off"}};
  }
  LowDistortionMapResult run(const FeaturePairs& p, LowDistortionMapOptions o = {}, Progress& progress = nullProgress()) const {
    return computeLowDistortionMap(a.V, a.F, sa, b.V, b.F, sb, p, o, progress);
  }
};

} // namespace

class TestLowDistortionMap : public QObject {
  Q_OBJECT
private slots:
  void symmetricDirichletDerivatives() {
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0, 1);
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::Matrix<double, 9, 1> q, x;
      for (int i = 0; i < 9; ++i) q(i) = n(rng), x(i) = n(rng);
      const RestTriangle rest = restTriangle(corner(q, 0), corner(q, 1), corner(q, 2));
      // Mapping a triangle onto itself (moved rigidly) is an isometry: the energy's minimum, 4.
      QVERIFY(std::abs(symmetricDirichlet(rest, corner(q, 0) + Eigen::Vector3d(1, 2, 3), corner(q, 1) + Eigen::Vector3d(1, 2, 3),
                                          corner(q, 2) + Eigen::Vector3d(1, 2, 3)) - 4) < 1e-9);
      const SymmetricDirichletTerm t = symmetricDirichletTerm(rest, corner(x, 0), corner(x, 1), corner(x, 2));
      auto value = [&](const Eigen::Matrix<double, 9, 1>& y) { return symmetricDirichlet(rest, corner(y, 0), corner(y, 1), corner(y, 2)); };
      QVERIFY2(gradientError(value, x, t.gradient) < 1e-5, qPrintable(QString::number(gradientError(value, x, t.gradient))));
      using Mat9 = Eigen::Matrix<double, 9, 9>;
      const double lowest = Eigen::SelfAdjointEigenSolver<Mat9>(t.hessian).eigenvalues().minCoeff();
      QVERIFY(lowest > -1e-9 * t.hessian.norm());  // projected onto the PSD cone
      // The spherical variant on a small positively oriented triangle of unit vectors.
      const Eigen::Vector3d c = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
      Eigen::Matrix<double, 9, 1> u;
      for (int i = 0; i < 3; ++i) u.segment<3>(3 * i) = (c + 0.1 * Eigen::Vector3d(n(rng), n(rng), n(rng))).normalized();
      if (corner(u, 0).dot(corner(u, 1).cross(corner(u, 2))) < 0) std::swap(u(3), u(6)), std::swap(u(4), u(7)), std::swap(u(5), u(8));
      const RestTriangle small = restTriangle(0.1 * corner(q, 0), 0.1 * corner(q, 1), 0.1 * corner(q, 2));
      const SymmetricDirichletTerm s = sphereSymmetricDirichletTerm(small, corner(u, 0), corner(u, 1), corner(u, 2));
      auto sphereValue = [&](const Eigen::Matrix<double, 9, 1>& y) {
        return sphereSymmetricDirichletTerm(small, corner(y, 0), corner(y, 1), corner(y, 2), false).value;
      };
      QVERIFY(gradientError(sphereValue, u, s.gradient) < 1e-5);
      // It is a barrier: infinite once the spherical triangle is flipped.
      QVERIFY(std::isinf(sphereSymmetricDirichletTerm(small, corner(u, 0), corner(u, 2), corner(u, 1), false).value));
    }
  }

  void pairsExactOnCertifiedMaps() {
    const HandCactus hc;
    const LowDistortionMapResult r = hc.run(hc.pairs);
    QCOMPARE(r.status, Status::Ok);
    QCOMPARE(r.pairsUsed, 3);
    QVERIFY(r.unmet.empty());
    for (int i = 0; i < 3; ++i) {  // manual and automatic pairs alike
      const FeaturePair& p = hc.pairs.pairs[i];
      const double angle = std::acos(std::clamp(r.sphereA.row(p.a).dot(r.sphere.row(p.b)), -1.0, 1.0));
      QVERIFY2(r.pairAngleRad[i] <= 1e-9 && angle <= 1e-7, qPrintable(QString::number(r.pairAngleRad[i])));
    }
    QVERIFY(std::isnan(r.pairAngleRad[3]));  // the disabled pair is not used
    QVERIFY(certifySphereMap(r.sphere, hc.b.F).valid());
    QVERIFY(certifySphereMap(r.sphereA, hc.a.F).valid());
    qInfo("energy %.3f -> %.3f in %d Newton steps, %.2f s", r.energyStart, r.energyEnd, r.iterations, r.seconds);
    QVERIFY(r.energyEnd < r.energyStart);
  }

  void automaticPairsLetGoWhenAsked() {
    const HandCactus hc;
    LowDistortionMapOptions o;
    o.releaseAutomaticPairs = true;
    const LowDistortionMapResult r = hc.run(hc.pairs, o);
    QCOMPARE(r.status, Status::Ok);
    for (int i = 0; i < 2; ++i) QVERIFY(r.pairAngleRad[i] <= 1e-9);  // manual pairs are never let go
    QVERIFY(std::isfinite(r.pairAngleRad[2]));
    qInfo("automatic pair let go: %.3g rad", r.pairAngleRad[2]);
    QVERIFY(r.unmet.empty());  // a pair let go is reported with its angle, not as unmet
  }

  void sameResultOnOneAndTwoThreads() {
    const HandCactus hc;
    LowDistortionMapOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const LowDistortionMapResult r1 = hc.run(hc.pairs, one), r2 = hc.run(hc.pairs, two);
    QVERIFY(r1.sphere == r2.sphere);
    QVERIFY(r1.sphereA == r2.sphereA);
  }

  // There is no time limit unless one is asked for (the result must not depend on the machine's
  // speed); one that has passed before the first step keeps the start, still certified.
  void timeLimitOnlyWhenAsked() {
    const HandCactus hc;
    QCOMPARE(LowDistortionMapOptions{}.maxSeconds, 0.0);
    LowDistortionMapOptions limited;
    limited.maxSeconds = 1e-9;
    const LowDistortionMapResult full = hc.run(hc.pairs), cut = hc.run(hc.pairs, limited);
    QCOMPARE(full.status, Status::Ok);
    QCOMPARE(cut.status, Status::Ok);
    QVERIFY(full.iterations > 0);
    QCOMPARE(cut.iterations, 0);
    QVERIFY(certifySphereMap(cut.sphere, hc.b.F).valid());
    QVERIFY(certifySphereMap(cut.sphereA, hc.a.F).valid());
  }

  void badPairsAreRefusedByRow() {
    const HandCactus hc;
    FeaturePairs outOfRange = hc.pairs, twiceA = hc.pairs, twiceB = hc.pairs;
    outOfRange.pairs[1].b = hc.b.vertexCount();
    twiceA.pairs[2].a = twiceA.pairs[0].a;
    twiceB.pairs[2].b = twiceB.pairs[1].b;
    const std::pair<const FeaturePairs*, const char*> cases[] = {
        {&outOfRange, "pair 2 (500, "}, {&twiceA, "pair 3 (10, 300): its A vertex is already paired by pair 1"},
        {&twiceB, "pair 3 (900, 600): its B vertex is already paired by pair 2"}};
    for (const auto& [pairs, expected] : cases) {
      const LowDistortionMapResult r = hc.run(*pairs);
      QCOMPARE(r.status, Status::BadInput);
      QVERIFY2(r.message.find(expected) == 0, r.message.c_str());
      QCOMPARE(r.sphere.rows(), Eigen::Index(0));  // nothing computed with half the pairs
    }
  }

  void cancelReturnsPromptly() {
    const HandCactus hc;
    CancelAfter cancel(50);
    const LowDistortionMapResult r = hc.run(hc.pairs, {}, cancel);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - cancel.at).count();
    QCOMPARE(r.status, Status::Cancelled);
    qInfo("returned %.3f s after the cancel", seconds);
    if (test::kTimingBoundsAsserted) QVERIFY(seconds < 0.5);
  }
};

QTEST_MAIN(TestLowDistortionMap)
#include "test_low_distortion_map.moc"
