// core/sphere/sphere_hierarchy: a mesh simplified on its sphere map keeps that map fold-free and
// the vertices asked for, and a moved coarse map carried back gives a certified fold-free map of
// the whole mesh with the coarse vertices exactly where the coarse map put them (real meshes).
#include "core/features/low_distortion_map.h"
#include "core/sphere/certify.h"
#include "core/sphere/sphere_hierarchy.h"
#include "core/sphere/sphere_map.h"
#include "support/test_support.h"

#include <QtTest>

#include <algorithm>
#include <set>
#include <tuple>

using namespace spheremorph::core;
using namespace spheremorph::test;

namespace {

// A cancel on the first poll.
class CancelAtOnce : public Progress {
public:
  [[nodiscard]] bool cancelled() const override { return true; }
};

} // namespace

class TestSphereHierarchy : public QObject {
  Q_OBJECT
private slots:
  void coarseLevelIsFoldFreeAndKeepsWhatItMust() {
    for (const char* name : {"cow.off", "camel.off"}) {
      const Mesh m = loadSample(name);
      const MatX3d s = computeSphereMap(m, {}, nullProgress()).sphere;
      const std::vector<int> keep = {0, 17, static_cast<int>(m.vertexCount()) - 1};
      const SphereHierarchy h = simplifyOnSphere(m.V, m.F, s, keep, 500, nullProgress());
      QCOMPARE(h.coarseVertices.size(), std::size_t(500));
      QCOMPARE(h.coarseF.rows(), Eigen::Index(2 * 500 - 4));  // still a closed genus-0 triangulation
      QVERIFY(certifySphereMap(coarseRows(h, s), h.coarseF).valid());
      const std::set<int> coarse(h.coarseVertices.begin(), h.coarseVertices.end());
      for (int v : keep) QVERIFY(coarse.count(v) == 1);
      // Every removed vertex lies in a coarse face with convex coordinates; the coarse ones in none.
      for (int v = 0; v < m.vertexCount(); ++v) {
        const int f = h.parameterFace[v];
        QCOMPARE(f < 0, coarse.count(v) == 1);
        if (f < 0) continue;
        QVERIFY(f < h.coarseF.rows());
        QVERIFY(h.parameterBary[v].minCoeff() >= 0 && std::abs(h.parameterBary[v].sum() - 1) < 1e-12);
      }
    }
  }

  void movedCoarseMapCarriedBackFoldFree() {
    // The moved coarse maps of the real use: the low-distortion map of camel and bear_bis
    // simplified to 800 vertices each.
    const Mesh a = loadSample("camel.off"), b = loadSample("bear_bis.off");
    const MatX3d sa = computeSphereMap(a, {}, nullProgress()).sphere, sb = computeSphereMap(b, {}, nullProgress()).sphere;
    const SphereHierarchy ha = simplifyOnSphere(a.V, a.F, sa, {}, 800, nullProgress());
    const SphereHierarchy hb = simplifyOnSphere(b.V, b.F, sb, {}, 800, nullProgress());
    const LowDistortionMapResult moved = computeLowDistortionMap(coarseRows(ha, a.V), ha.coarseF, coarseRows(ha, sa),
                                                                 coarseRows(hb, b.V), hb.coarseF, coarseRows(hb, sb),
                                                                 {}, {}, nullProgress());
    QCOMPARE(moved.status, Status::Ok);
    for (const auto& [h, m, coarse] : {std::tuple{&ha, &a, &moved.sphereA}, std::tuple{&hb, &b, &moved.sphere}}) {
      const ProlongedSphereMap p = prolongSphereMap(*h, *coarse, nullProgress());
      QVERIFY(p.ok);
      QVERIFY(certifySphereMap(p.sphere, m->F).valid());
      for (std::size_t i = 0; i < h->coarseVertices.size(); ++i)
        QVERIFY(p.sphere.row(h->coarseVertices[i]) == coarse->row(static_cast<Eigen::Index>(i)));
      qInfo("%lld vertices, %d left off their carried points", static_cast<long long>(m->vertexCount()), p.fallbacks);
      QVERIFY(p.fallbacks < m->vertexCount() / 4);
    }
  }

  void cancelReturnsNoMap() {
    const Mesh m = loadSample("cow.off");
    const MatX3d s = computeSphereMap(m, {}, nullProgress()).sphere;
    const SphereHierarchy h = simplifyOnSphere(m.V, m.F, s, {}, 300, nullProgress());
    CancelAtOnce cancel;
    QVERIFY(!prolongSphereMap(h, coarseRows(h, s), cancel).ok);
  }
};

QTEST_GUILESS_MAIN(TestSphereHierarchy)
#include "test_sphere_hierarchy.moc"
