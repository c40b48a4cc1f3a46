// Tests of the spherical mapping stage (thesis §2.2): exact certificate, fold-free starts and
// optimised maps on real CGAL meshes, known answers on convex meshes, fallbacks, cancel, cache.
#include "core/common/progress.h"
#include "core/mesh/primitives.h"
#include "core/mesh/subdivision.h"
#include "core/sphere/certify.h"
#include "core/sphere/initial_maps.h"
#include "core/sphere/progressive_embedding.h"
#include "core/sphere/sphere_geometry.h"
#include "core/sphere/sphere_map.h"
#include "support/test_support.h"

#include <QtTest>

#include <chrono>
#include <filesystem>
#include <thread>

using namespace spheremorph;
using namespace spheremorph::core;

namespace {

MatX3d projected(const Mesh& m) {
  MatX3d P = normalisedTargets(m.V, m.F);
  normaliseRows(P);
  return P;
}

double maxRowDistance(const MatX3d& A, const MatX3d& B) { return (A - B).rowwise().norm().maxCoeff(); }

void requireValid(const SphereMapResult& r, const char* what) {
  if (r.status != Status::Ok) qWarning("%s: %s", what, r.message.c_str());
  QCOMPARE(r.status, Status::Ok);
  QCOMPARE(r.flipped, 0);
  QCOMPARE(r.degenerate, 0);
  QVERIFY(r.minDet > 0);
}

} // namespace

class TestSphereMap : public QObject {
  Q_OBJECT

private slots:
  void certificateCountsFlipsAndDegeneracies() {
    const Mesh ico = makeIcosphere(2);
    SphereCertificate c = certifySphereMap(ico.V, ico.F);
    QVERIFY(c.valid());
    QCOMPARE(c.degree, 1);
    // A mirror image has every face flipped.
    MatX3d mirrored = ico.V;
    mirrored.col(0) *= -1;
    c = certifySphereMap(mirrored, ico.F);
    QCOMPARE(c.flipped, ico.faceCount());
    QVERIFY(!c.valid());
    // Two vertices of a face at the same point make it degenerate (exactly zero).
    MatX3d collapsed = ico.V;
    collapsed.row(ico.F(0, 1)) = collapsed.row(ico.F(0, 0));
    c = certifySphereMap(collapsed, ico.F);
    QVERIFY(c.degenerate >= 1);
    QVERIFY(!c.valid());
    // Every vertex at one point: all degenerate.
    MatX3d point = MatX3d::Zero(ico.vertexCount(), 3);
    point.col(2).setOnes();
    c = certifySphereMap(point, ico.F);
    QCOMPARE(c.degenerate, ico.faceCount());
  }

  void convexMeshesMapToTheirProjection() {
    // Thesis §2.2.2: in a convex model the optimum is the projection itself.
    for (const Mesh& m : {makeOctahedron(), makeIcosphere(1), makeIcosphere(3)}) {
      SphereMapOptions o;
      o.init = InitialMapMethod::Progressive;
      const SphereMapResult r = computeSphereMap(m, o);
      requireValid(r, "convex");
      const MatX3d P = projected(m);
      QVERIFY2(maxRowDistance(r.sphere, P) < 2e-3, std::to_string(maxRowDistance(r.sphere, P)).c_str());
      QVERIFY(std::abs(r.objective - m.vertexCount()) < 1e-4 * m.vertexCount());
    }
  }

  void laplaceKeepsAValidProjection() {
    // The projection of a sphere mesh is already fold-free: the thesis smoothing stops at once.
    const Mesh m = makeIcosphere(2);
    SphereMapOptions o;
    o.init = InitialMapMethod::Laplace;
    o.solver = SphereSolver::None;
    const SphereMapResult r = computeSphereMap(m, o);
    requireValid(r, "laplace icosphere");
    QCOMPARE(r.initUsed, InitialMapMethod::Laplace);
    QVERIFY(!r.fallbackUsed);
    QCOMPARE(r.initIterations, 0);
  }

  void progressiveStartIsFoldFreeOnRealMeshes() {
    for (const char* name : {"hand.off", "dino.off", "camel.off", "armadillo.off"}) {
      const Mesh m = test::loadSample(name);
      const MatX3d P = normalisedTargets(m.V, m.F);
      const ProgressiveEmbedding pe = progressiveEmbedding(m.F, m.vertexCount(), P, automaticEpsilon(m.faceCount()), nullProgress());
      QVERIFY2(pe.ok, pe.message.c_str());
      const SphereCertificate c = certifySphereMap(pe.X, m.F);
      QVERIFY2(c.valid(), name);
      QVERIFY(c.minDet > kMinSafeDet);
    }
  }

  void progressiveStartOnNonStarShapedSynthetic() {
    const Mesh c = makeCShape(3);
    SphereMapOptions o;
    o.init = InitialMapMethod::Progressive;
    o.solver = SphereSolver::None;
    requireValid(computeSphereMap(c, o), "C shape start");
    o.solver = SphereSolver::Tailored;
    const SphereMapResult r = computeSphereMap(c, o);
    requireValid(r, "C shape optimised");
    // The naive projection of the C folds; the optimised map does not, and is close to it.
    QVERIFY(certifySphereMap(projected(c), c.F).flipped > 0);
    QVERIFY(r.objective > r.initialObjective);
  }

  void optimisedMapsAreCertifiedOnRealMeshes() {
    for (const char* name : {"cactus.off", "hand.off", "dino.off", "camel.off", "armadillo.off"}) {
      const Mesh m = test::loadSample(name);
      SphereMapOptions o;  // defaults: multi-resolution start, tailored solver
      const SphereMapResult r = computeSphereMap(m, o);
      requireValid(r, name);
      QVERIFY2(r.objective >= r.initialObjective - 1e-9, name);
      QVERIFY(r.areaRatioP01 > 0 && r.areaRatioP99 >= r.areaRatioP01);
      // An independent check of the certificate on the returned map.
      QVERIFY(certifySphereMap(r.sphere, m.F).valid());
      QCOMPARE(r.sphere.rows(), m.V.rows());
      QVERIFY(((r.sphere.rowwise().norm().array() - 1.0).abs() < 1e-12).all());
    }
  }

  void areaRatioSpreadIsBoundedOnBullAndMan() {
    // Issue 3's target on the meshes that missed it: bull (p99/p1 116 with the capped margins and
    // ε = 0.2·4π/#F; uncapped area margins at the default ε keep every large model face's share)
    // and man (289 while phase-one sweeps left 1,454 faces below their margins; the Newton steps on
    // the patch around them lift them: 89).
    for (const char* name : {"bull.off", "man.off"}) {
      const Mesh m = test::loadSample(name);
      const SphereMapResult r = computeSphereMap(m, SphereMapOptions{});
      requireValid(r, name);
      qInfo("%s: area ratio p1 %.4f, p99 %.3f, p99/p1 %.1f, objective %.2f", name, r.areaRatioP01, r.areaRatioP99,
            r.areaRatioP99 / r.areaRatioP01, r.objective);
      QVERIFY(r.areaRatioP01 > 0);
      QVERIFY2(r.areaRatioP99 <= 100 * r.areaRatioP01,
               (std::string(name) + ": p99/p1 " + std::to_string(r.areaRatioP99 / r.areaRatioP01)).c_str());
    }
  }

  void thesisInitialMapsAreValidOrFallBack() {
    for (const char* name : {"hand.off", "dino.off", "camel.off"}) {
      const Mesh m = test::loadSample(name);
      for (InitialMapMethod init : {InitialMapMethod::Laplace, InitialMapMethod::Thermal}) {
        SphereMapOptions o;
        o.init = init;
        o.solver = SphereSolver::None;
        const SphereMapResult r = computeSphereMap(m, o);
        requireValid(r, name);
        if (r.fallbackUsed) {
          QCOMPARE(r.initUsed, InitialMapMethod::Progressive);
          QVERIFY(!r.fallbackReason.empty());
        } else {
          QCOMPARE(r.initUsed, init);
        }
      }
    }
  }

  void laplaceReportsCollapseAndFolds() {
    // A start with every vertex in one small cap collapses instead of unfolding.
    const Mesh m = test::loadSample("hand.off");
    MatX3d X = MatX3d::Zero(m.vertexCount(), 3);
    for (int v = 0; v < X.rows(); ++v) X.row(v) = Eigen::RowVector3d(1e-3 * m.V(v, 0), 1e-3 * m.V(v, 1), 1).normalized();
    const InitialMap r = laplaceSmoothing(m.F, X, 50, nullProgress());
    QVERIFY(!r.ok);
    QVERIFY2(r.message.find("collapsed") != std::string::npos || r.message.find("folded") != std::string::npos,
             r.message.c_str());
  }

  void rejectsMeshesThatAreNotGenus0() {
    const SphereMapResult torus = computeSphereMap(makeVoxelTorus(1), SphereMapOptions{});
    QCOMPARE(torus.status, Status::BadInput);
    QVERIFY2(torus.message.find("genus 1") != std::string::npos, torus.message.c_str());
    Mesh open = makeIcosphere(1);
    open.F.conservativeResize(open.F.rows() - 1, 3);
    const SphereMapResult r = computeSphereMap(open, SphereMapOptions{});
    QCOMPARE(r.status, Status::BadInput);
    QVERIFY2(r.message.find("boundary") != std::string::npos, r.message.c_str());
    QCOMPARE(r.sphere.rows(), 0);
  }

  void multiResolutionMatchesTheSingleLevelStart() {
    // Issue 17: the multi-resolution map (the default start) keeps the quality of the single-level
    // one, here the thesis's Laplacian start on the meshes where it works: fold-free, an objective
    // at least as high (measured 0.6–1.1 % higher), area ratios as tight.
    for (const char* name : {"hand.off", "cow.off", "homer.off"}) {
      const Mesh m = test::loadSample(name);
      SphereMapOptions single;
      single.init = InitialMapMethod::Laplace;
      const SphereMapResult s = computeSphereMap(m, single);
      const SphereMapResult r = computeSphereMap(m, SphereMapOptions{});
      requireValid(s, name);
      requireValid(r, name);
      QCOMPARE(s.initUsed, InitialMapMethod::Laplace);
      QCOMPARE(r.initUsed, InitialMapMethod::Progressive);
      QVERIFY(!r.fallbackUsed);
      const double spreadS = s.areaRatioP99 / s.areaRatioP01, spreadR = r.areaRatioP99 / r.areaRatioP01;
      qInfo("%s: objective %.2f (single level %.2f), p99/p1 %.1f (%.1f)", name, r.objective, s.objective, spreadR, spreadS);
      QVERIFY2(r.objective >= s.objective * (1 - 1e-3), name);
      QVERIFY2(spreadR <= 100 && spreadR <= 1.15 * spreadS, name);
      QVERIFY2(r.areaRatioP01 >= 0.95 * s.areaRatioP01, name);
    }
  }

  void multiResolutionMapOfARefinedMesh() {
    // cow refined by Loop subdivision (23k faces), where the Laplacian start fails: certified
    // fold-free in the caller's vertex order (the solver works in a Hilbert-curve order), with
    // the same area-ratio bound.
    const Mesh m = loopSubdivision(test::loadSample("cow.off"), 1);
    QCOMPARE(m.faceCount(), 4 * 5804);
    const SphereMapResult r = computeSphereMap(m, SphereMapOptions{});
    requireValid(r, "cow x4");
    QVERIFY(certifySphereMap(r.sphere, m.F).valid());
    QVERIFY(r.areaRatioP99 <= 100 * r.areaRatioP01);
    // The report's objective is the one of the returned rows: each sphere point belongs to its
    // own vertex, not to the vertex of the same index in the solver's order.
    QVERIFY(std::abs(sphereObjective(r.sphere, normalisedTargets(m.V, m.F)) - r.objective) < 1e-9 * r.objective);
  }

  void cancelStopsPromptly() {
    // Tailored: during the start or the sweeps of a large mesh. Ipopt: inside its iterations on
    // hand (whose start takes milliseconds), through its evaluation callbacks.
    for (SphereSolver solver : {SphereSolver::Tailored, SphereSolver::Ipopt}) {
      const Mesh m = test::loadSample(solver == SphereSolver::Ipopt ? "hand.off" : "armadillo.off");
      FlagProgress progress;
      std::chrono::steady_clock::time_point cancelledAt;
      std::thread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(solver == SphereSolver::Ipopt ? 1000 : 400));
        cancelledAt = std::chrono::steady_clock::now();
        progress.cancel();
      });
      SphereMapOptions o;
      o.solver = solver;
      const SphereMapResult r = computeSphereMap(m, o, progress);
      const auto returnedAt = std::chrono::steady_clock::now();
      canceller.join();
      QCOMPARE(r.status, Status::Cancelled);
      const double lag = std::chrono::duration<double>(returnedAt - cancelledAt).count();
      qInfo("%s: returned %.3f s after cancel", sphereSolverName(solver), lag);
      // Ipopt: every evaluation callback polls and throws on cancel, which Ipopt's catch-all turns
      // into an immediate return, so the wait is at most one linear solve.
      // (Asserted in the release build; under ASan the lag measures the instrumentation, test_support.h.)
      QVERIFY2(spheremorph::test::withinCancelBound(lag), std::to_string(lag).c_str());
    }
  }

  void cacheReturnsTheSameMap() {
    const Mesh m = test::loadSample("cactus.off");
    SphereMapOptions o;
    o.cacheDir = test::makeTempDir("sphere-cache");
    const SphereMapResult first = computeSphereMap(m, o);
    requireValid(first, "cache first");
    QVERIFY(!first.fromCache);
    QCOMPARE(std::distance(std::filesystem::directory_iterator(o.cacheDir), std::filesystem::directory_iterator{}), 1L);
    const SphereMapResult second = computeSphereMap(m, o);
    QVERIFY(second.fromCache);
    QCOMPARE(second.status, Status::Ok);
    QVERIFY(second.sphere == first.sphere);
    // Other options or another mesh miss the cache.
    o.epsilon = 2 * first.epsilon;
    QVERIFY(!computeSphereMap(m, o).fromCache);
  }

  void reportHasTheDocumentedKeys() {
    const Mesh m = makeIcosphere(1);
    const SphereMapResult r = computeSphereMap(m, SphereMapOptions{});
    const Json j = sphereMapReportJson(r, m);
    for (const char* key : {"vertices", "faces", "init", "init_seconds", "init_iterations", "solver",
                            "optimize_seconds", "iterations", "objective", "flipped", "degenerate", "min_det",
                            "area_ratio_p01", "area_ratio_p99"})
      QVERIFY2(j.contains(key), key);
    QCOMPARE(j.at("faces").get<double>(), 80.0);
    QCOMPARE(j.at("flipped").get<double>(), 0.0);
  }
};

QTEST_GUILESS_MAIN(TestSphereMap)
#include "test_sphere_map.moc"
