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

  void brechbuhlerIsCertifiedOrReportedAsFailure() {
    // The comparison formulation may fail to converge; it must then never return a folded map.
    const Mesh m = makeIcosphere(1);
    SphereMapOptions o;
    o.init = InitialMapMethod::Progressive;
    o.solver = SphereSolver::Brechbuhler;
    o.maxIterations = 200;
    const SphereMapResult r = computeSphereMap(m, o);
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
