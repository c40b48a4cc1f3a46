// core/features/low_distortion_map (issue 13): the symmetric Dirichlet terms' derivatives, and on
// real meshes (hand -> cactus) every enabled pair exact to 1e-9 rad on maps certified fold-free,
// a lower energy than the start, coarse steps that make progress, the coarse basis's
// interpolation, the coarse-to-fine map over simplified models, the same result on 1 and 2
// threads, bad pairs refused with the pair named, and a cancel that returns promptly without a
// result.
#include "core/features/coarse_sphere_basis.h"
#include "core/features/low_distortion_map.h"
#include "core/features/symmetric_dirichlet.h"
#include "core/sphere/certify.h"
#include "core/sphere/sphere_geometry.h"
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

  // The closed-form Hessian is the exact one with its negative eigenvalues clamped: compared with
  // the finite-difference Hessian of E over J's columns (x1, x2), projected by an eigensolve and
  // pulled back to the corners, on stretched, squeezed, nearly isometric and nearly singular maps.
  void symmetricDirichletHessianIsTheProjectedExactOne() {
    using Vec6 = Eigen::Matrix<double, 6, 1>;
    using Mat6 = Eigen::Matrix<double, 6, 6>;
    auto energy = [](const Vec6& X) {
      const Eigen::Vector3d x1 = X.head<3>(), x2 = X.tail<3>();
      const double S = X.squaredNorm(), q = x1.cross(x2).squaredNorm();
      return S + S / q;
    };
    std::mt19937 rng(11);
    std::normal_distribution<double> n(0, 1);
    const double scales[] = {1.0, 0.3, 3.0, 1e-2};
    int clamped = 0;
    for (int trial = 0; trial < 40; ++trial) {
      Eigen::Matrix<double, 9, 1> q, x;
      for (int i = 0; i < 9; ++i) q(i) = n(rng);
      const RestTriangle rest = restTriangle(corner(q, 0), corner(q, 1), corner(q, 2));
      // Corners: the rest triangle turned, one edge direction scaled, plus noise.
      const Eigen::Matrix3d R = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
      const double s = scales[trial % 4];
      for (int i = 0; i < 3; ++i) {
        Eigen::Vector3d p = corner(q, i);
        p.x() *= s;
        x.segment<3>(3 * i) = R * p + (trial % 3 == 0 ? 0.0 : 0.05) * Eigen::Vector3d(n(rng), n(rng), n(rng));
      }
      const SymmetricDirichletTerm t = symmetricDirichletTerm(rest, corner(x, 0), corner(x, 1), corner(x, 2));
      // J's columns and the linear map C (6 x 9) from corners to them.
      const Eigen::Matrix2d& D = rest.inverseEdges;
      const double coef[2][3] = {{-(D(0, 0) + D(1, 0)), D(0, 0), D(1, 0)}, {-(D(0, 1) + D(1, 1)), D(0, 1), D(1, 1)}};
      Eigen::Matrix<double, 6, 9> C = Eigen::Matrix<double, 6, 9>::Zero();
      for (int k = 0; k < 2; ++k)
        for (int i = 0; i < 3; ++i) C.block<3, 3>(3 * k, 3 * i) = coef[k][i] * Eigen::Matrix3d::Identity();
      const Vec6 X = C * x;
      Mat6 H;
      const double h = 1e-5 * X.norm();
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) {
          const Vec6 ea = Vec6::Unit(a) * h, eb = Vec6::Unit(b) * h;
          H(a, b) = (energy(X + ea + eb) - energy(X + ea - eb) - energy(X - ea + eb) + energy(X - ea - eb)) / (4 * h * h);
        }
      const Eigen::SelfAdjointEigenSolver<Mat6> eig(0.5 * (H + H.transpose()));
      clamped += eig.eigenvalues().minCoeff() < 0;
      const Mat6 projected = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() * eig.eigenvectors().transpose();
      const Eigen::Matrix<double, 9, 9> expected = C.transpose() * projected * C;
      const double error = (t.hessian - expected).norm() / expected.norm();
      QVERIFY2(error < 1e-4, qPrintable(QString("trial %1: relative error %2").arg(trial).arg(error)));
    }
    QVERIFY(clamped > 10);  // the cases clamp eigenvalues, so the projection itself is tested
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

  // The coarse basis: every point of the hand's map inside its coarse triangle (barycentric
  // weights >= 0, summing to 1), the pinned points coarse vertices that do not move, and the
  // prolongation of an infinitesimal rotation of the coarse vertices the same rotation of the fine
  // points (to the gnomonic factor |Σ β_i c_i| >= cos of the coarse triangles' size).
  void coarseBasisInterpolatesTheSphere() {
    const HandCactus hc;
    const std::vector<int> pinned = {10, 500};
    const CoarseSphereBasis basis = makeCoarseSphereBasis(hc.sa, pinned, 300);
    QVERIFY(basis.dofs >= 280 && basis.dofs <= 300);
    QCOMPARE(basis.points.rows(), Eigen::Index(basis.dofs + 2));
    for (int v : pinned) {
      const auto& c = basis.corner[static_cast<std::size_t>(v)];
      const Eigen::Vector3d& w = basis.weight[static_cast<std::size_t>(v)];
      int at = -1;
      for (int k = 0; k < 3; ++k)
        if (basis.points.row(c[static_cast<std::size_t>(k)]) == hc.sa.row(v)) at = k;
      QVERIFY(at >= 0);
      QCOMPARE(basis.dof[static_cast<std::size_t>(c[static_cast<std::size_t>(at)])], -1);
      QVERIFY(std::abs(w(at) - 1.0) < 1e-12);
    }
    const int nv = static_cast<int>(hc.sa.rows());
    std::vector<int> var(nv);
    std::vector<Eigen::Matrix<double, 2, 3>> T(nv);
    for (int v = 0; v < nv; ++v) {
      const Eigen::Vector3d& w = basis.weight[static_cast<std::size_t>(v)];
      QVERIFY(w.minCoeff() >= -1e-12 && std::abs(w.sum() - 1.0) < 1e-12);
      var[v] = v;
      T[v] = tangentBasis(rowOf(hc.sa, v));
    }
    const Eigen::SparseMatrix<double> P = coarseProlongation(basis, var, nv, T);
    const Eigen::Vector3d omega(0.3, -0.5, 0.8);
    Eigen::VectorXd coarse(2 * basis.dofs);
    for (Eigen::Index i = 0; i < basis.points.rows(); ++i) {
      const int d = basis.dof[static_cast<std::size_t>(i)];
      if (d >= 0) coarse.segment<2>(2 * d) = tangentBasis(rowOf(basis.points, static_cast<int>(i))) * omega.cross(rowOf(basis.points, static_cast<int>(i)));
    }
    const Eigen::VectorXd fine = P * coarse;
    double worst = 0;
    int checked = 0;
    for (int v = 0; v < nv; ++v) {
      const auto& c = basis.corner[static_cast<std::size_t>(v)];
      if (basis.dof[static_cast<std::size_t>(c[0])] < 0 || basis.dof[static_cast<std::size_t>(c[1])] < 0 ||
          basis.dof[static_cast<std::size_t>(c[2])] < 0)
        continue;
      const Eigen::Vector2d exact = T[v] * omega.cross(rowOf(hc.sa, v));
      worst = std::max(worst, (fine.segment<2>(2 * v) - exact).norm() / omega.norm());
      ++checked;
    }
    QVERIFY(checked > nv * 9 / 10);
    qInfo("worst rotation error %.4f over %d points", worst, checked);
    QVERIFY(worst < 1.0 - std::cos(2.0 * std::sqrt(4 * M_PI / 300)));
  }

  // Coarse steps make progress that free steps alone do not: with a single free step per
  // relaxation, the coarse levels before it end at a lower energy, with the pairs still exact and
  // both maps certified.
  void coarseStepsMoveWholeRegions() {
    const HandCactus hc;
    LowDistortionMapOptions coarseFirst, freeOnly;
    coarseFirst.relaxIterations = freeOnly.relaxIterations = 1;
    freeOnly.coarseLevels.clear();
    const LowDistortionMapResult coarse = hc.run(hc.pairs, coarseFirst), fine = hc.run(hc.pairs, freeOnly);
    QCOMPARE(coarse.status, Status::Ok);
    QCOMPARE(fine.status, Status::Ok);
    QVERIFY(coarse.unmet.empty());
    QVERIFY(certifySphereMap(coarse.sphere, hc.b.F).valid());
    QVERIFY(certifySphereMap(coarse.sphereA, hc.a.F).valid());
    qInfo("energy %.3f with coarse steps, %.3f with one free step", coarse.energyEnd, fine.energyEnd);
    QVERIFY(coarse.energyEnd < fine.energyEnd);
  }

  // By default the automatic pairs are let go in the first pass only and end exact
  // (pairsExactOnCertifiedMaps); let go in the last pass as well (as the simplified models of the
  // coarse-to-fine map are), the automatic pair moves off its partner and the manual ones do not.
  void automaticPairsLetGoWhenAsked() {
    const HandCactus hc;
    LowDistortionMapOptions o;
    QVERIFY(o.releaseAutomaticPairs && !o.releaseInLastPass);
    o.releaseInLastPass = true;
    const LowDistortionMapResult r = hc.run(hc.pairs, o);
    QCOMPARE(r.status, Status::Ok);
    for (int i = 0; i < 2; ++i) QVERIFY(r.pairAngleRad[i] <= 1e-9);  // manual pairs are never let go
    QVERIFY(std::isfinite(r.pairAngleRad[2]) && r.pairAngleRad[2] > 1e-3);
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

  // A pull that its free steps leave unfinished (a pair still over a step from its partner) is
  // taken up again by coarse steps: with one free step per pull phase they run, and the pairs are
  // still exact, the maps fold-free. With the default budget fewer of them are needed.
  void unfinishedPullsTakeCoarseSteps() {
    const HandCactus hc;
    LowDistortionMapOptions hurried;
    hurried.pullIterations = 1;
    const LowDistortionMapResult quick = hc.run(hc.pairs, hurried), full = hc.run(hc.pairs);
    QVERIFY(quick.coarsePulls > full.coarsePulls);
    for (const LowDistortionMapResult* r : {&quick, &full}) {
      QCOMPARE(r->status, Status::Ok);
      QVERIFY(r->unmet.empty());
      QVERIFY(certifySphereMap(r->sphere, hc.b.F).valid());
      QVERIFY(certifySphereMap(r->sphereA, hc.a.F).valid());
    }
  }

  void coarseToFinePairsExactOnCertifiedMaps() {
    const HandCactus hc;
    LowDistortionMapOptions o;
    o.coarseMeshVertices = {150};  // hand 1,197 and cactus 620 vertices: both over twice that
    o.coarseToFineFrom = 0;
    const LowDistortionMapResult r = hc.run(hc.pairs, o);
    QCOMPARE(r.status, Status::Ok);
    QCOMPARE(r.coarseMesh.verticesA, 150);
    QCOMPARE(r.coarseMesh.verticesB, 150);
    QVERIFY(r.coarseMesh.iterations > 0 && r.iterations > r.coarseMesh.iterations);
    QVERIFY(r.unmet.empty());
    for (int i = 0; i < 3; ++i) QVERIFY2(r.pairAngleRad[i] <= 1e-9, qPrintable(QString::number(r.pairAngleRad[i])));
    QVERIFY(certifySphereMap(r.sphere, hc.b.F).valid());
    QVERIFY(certifySphereMap(r.sphereA, hc.a.F).valid());
    QCOMPARE(r.coarseMesh.levels, 1);
    // Two levels: the 300-vertex models solved through 75-vertex ones (and alone: here the way
    // through the smaller level has the lower energy).
    o.coarseMeshVertices = {300, 75};
    const LowDistortionMapResult two = hc.run(hc.pairs, o);
    QCOMPARE(two.status, Status::Ok);
    QCOMPARE(two.coarseMesh.levels, 2);
    QCOMPARE(two.coarseMesh.verticesB, 300);
    QVERIFY(two.unmet.empty());
    for (int i = 0; i < 3; ++i) QVERIFY2(two.pairAngleRad[i] <= 1e-9, qPrintable(QString::number(two.pairAngleRad[i])));
    QVERIFY(certifySphereMap(two.sphere, hc.b.F).valid());
    QVERIFY(certifySphereMap(two.sphereA, hc.a.F).valid());
    // Below the size, and by default below coarseToFineFrom vertices, the single-level map runs.
    o.coarseMeshVertices = {400};
    QCOMPARE(hc.run(hc.pairs, o).coarseMesh.verticesA, 0);
    QCOMPARE(hc.run(hc.pairs).coarseMesh.levels, 0);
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
    // The single level, then the coarse-to-fine map cancelled in its simplification, early and
    // late in its coarse level, and in its full level (it polls about 660 times in all); with two
    // levels (about 1,340 polls), in the coarse level's solve through the smaller one, in its solve
    // alone, and in the full level.
    LowDistortionMapOptions coarseToFine;
    coarseToFine.coarseMeshVertices = {150};
    coarseToFine.coarseToFineFrom = 0;
    LowDistortionMapOptions nested = coarseToFine;  // the 300-vertex level solved both ways, then the full one
    nested.coarseMeshVertices = {300, 75};
    for (const auto& [options, after] : {std::pair{LowDistortionMapOptions{}, 50}, std::pair{coarseToFine, 0},
                                         std::pair{coarseToFine, 50}, std::pair{coarseToFine, 250},
                                         std::pair{coarseToFine, 600}, std::pair{nested, 300},
                                         std::pair{nested, 850}, std::pair{nested, 1250}}) {
      CancelAfter cancel(after);
      const LowDistortionMapResult r = hc.run(hc.pairs, options, cancel);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - cancel.at).count();
      QCOMPARE(r.status, Status::Cancelled);
      qInfo("cancelled after %d polls: returned %.3f s after the cancel", after, seconds);
      if (test::kTimingBoundsAsserted) QVERIFY(seconds < 0.5);
    }
  }
};

QTEST_MAIN(TestLowDistortionMap)
#include "test_low_distortion_map.moc"
