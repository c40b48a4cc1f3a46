// The tailored solver against the Ipopt reference of thesis eq. 2.4–2.6, on small meshes.
#include "core/mesh/primitives.h"
#include "core/sphere/certify.h"
#include "core/sphere/sphere_geometry.h"
#include "core/sphere/sphere_map.h"
#include "support/test_support.h"

#include <QtTest>

using namespace spheremorph;
using namespace spheremorph::core;

class TestSphereSolvers : public QObject {
  Q_OBJECT

private slots:
  void ipoptMapsConvexMeshesToTheirProjection() {
    const Mesh m = makeIcosphere(2);
    SphereMapOptions o;
    o.init = InitialMapMethod::Progressive;
    o.solver = SphereSolver::Ipopt;
    const SphereMapResult r = computeSphereMap(m, o);
    QCOMPARE(r.status, Status::Ok);
    QVERIFY(r.converged);
    MatX3d P = normalisedTargets(m.V, m.F);
    normaliseRows(P);
    QVERIFY((r.sphere - P).rowwise().norm().maxCoeff() < 1e-5);
  }

  void tailoredReachesIpoptObjective() {
    for (const char* name : {"cactus.off", "hand.off"}) {
      const Mesh m = test::loadSample(name);
      SphereMapOptions o;
      o.init = InitialMapMethod::Progressive;
      const SphereMapResult tailored = computeSphereMap(m, o);
      QCOMPARE(tailored.status, Status::Ok);
      o.solver = SphereSolver::Ipopt;
      o.maxIterations = 500;
      const SphereMapResult ipopt = computeSphereMap(m, o);
      QCOMPARE(ipopt.status, Status::Ok);
      QVERIFY2(ipopt.converged, name);
      QCOMPARE(ipopt.flipped, 0);
      // Ipopt enforces det >= margin up to its tolerance; the tailored solver keeps it strictly.
      QVERIFY(ipopt.marginReached > 0.99);
      QCOMPARE(tailored.marginReached, 1.0);
      qInfo("%s: tailored %.4f (%d sweeps, %.2f s), ipopt %.4f (%d iterations, %.2f s)", name, tailored.objective,
            tailored.iterations, tailored.optimizeSeconds, ipopt.objective, ipopt.iterations, ipopt.optimizeSeconds);
      QVERIFY(tailored.objective >= 0.99 * ipopt.objective);
    }
  }

  void brechbuhlerConvergesToEqualAreas() {
    // Brechbühler's formulation (eq. 2.1–2.3, areas in a ±20 % band) on a non-convex model (the
    // C shape, 540 faces) from the fold-free start, whose areas are far from equal: Ipopt must
    // report convergence, every face must be in the band, and the map certified fold-free.
    const Mesh m = makeCShape(3);
    SphereMapOptions o;
    o.init = InitialMapMethod::Progressive;
    o.solver = SphereSolver::None;
    const SphereMapResult start = computeSphereMap(m, o);
    QCOMPARE(start.status, Status::Ok);
    o.solver = SphereSolver::Brechbuhler;
    o.maxIterations = 3000;
    const SphereMapResult r = computeSphereMap(m, o);
    qInfo("C shape (%d faces): %s; %d iterations, %.2f s", m.faceCount(), r.message.c_str(), r.iterations,
          r.optimizeSeconds);
    QCOMPARE(r.status, Status::Ok);
    QVERIFY2(r.converged, r.solverMessage.c_str());
    QVERIFY(certifySphereMap(r.sphere, m.F).valid());
    QCOMPARE(r.flipped, 0);
    const double unit = 4 * M_PI / m.faceCount();
    double startMin = 1e9, startMax = 0, lo = 1e9, hi = 0, cosStart = 0, cosEnd = 0;
    for (int f = 0; f < m.faceCount(); ++f) {
      const Eigen::Vector3d a = rowOf(r.sphere, m.F(f, 0)), b = rowOf(r.sphere, m.F(f, 1)), c = rowOf(r.sphere, m.F(f, 2));
      lo = std::min(lo, sphericalTriangleArea(a, b, c) / unit);
      hi = std::max(hi, sphericalTriangleArea(a, b, c) / unit);
      const double s0 = sphericalTriangleArea(rowOf(start.sphere, m.F(f, 0)), rowOf(start.sphere, m.F(f, 1)),
                                              rowOf(start.sphere, m.F(f, 2))) / unit;
      startMin = std::min(startMin, s0);
      startMax = std::max(startMax, s0);
      for (int k = 0; k < 3; ++k) {
        cosEnd += r.sphere.row(m.F(f, k)).dot(r.sphere.row(m.F(f, (k + 1) % 3)));
        cosStart += start.sphere.row(m.F(f, k)).dot(start.sphere.row(m.F(f, (k + 1) % 3)));
      }
    }
    qInfo("face areas / (4pi/#F): start [%.3f, %.3f], Brechbuhler [%.4f, %.4f]; sum of edge cosines %.2f -> %.2f",
          startMin, startMax, lo, hi, cosStart, cosEnd);
    QVERIFY(startMin < 0.5 && startMax > 2);  // the start is far from the band
    QVERIFY(lo > 0.8 - 1e-6 && hi < 1.2 + 1e-6);
    QVERIFY(cosEnd > cosStart);
  }

  void brechbuhlerStoppedEarlySaysSo() {
    // Out of iterations: the result says it did not converge, and is never a folded map.
    const Mesh m = makeCShape(3);
    SphereMapOptions o;
    o.init = InitialMapMethod::Progressive;
    o.solver = SphereSolver::Brechbuhler;
    o.maxIterations = 5;
    const SphereMapResult r = computeSphereMap(m, o);
    QVERIFY(!r.converged);
    if (r.status == Status::Ok) {
      QVERIFY(certifySphereMap(r.sphere, m.F).valid());
    } else {
      QCOMPARE(r.status, Status::Failed);
      QCOMPARE(r.sphere.rows(), 0);
    }
  }
};

QTEST_GUILESS_MAIN(TestSphereSolvers)
#include "test_sphere_solvers.moc"
