// core/merge/overlay_relaxation (issue 13): on a real overlay (hand -> cactus) the relaxed merged
// mesh keeps its topology, its sphere positions and every model vertex exactly where it was, stays
// inside its hosts, passes the exact fold check at both ends, and its map distortion falls; the
// threads do not change it; a cancel returns without a result.
#include "core/merge/merge_maps.h"
#include "core/merge/merged_check.h"
#include "core/merge/overlay_relaxation.h"
#include "core/morph/map_distortion.h"
#include "core/sphere/sphere_map.h"
#include "support/test_support.h"

#include <QtTest>

using namespace spheremorph::core;
using namespace spheremorph::test;

namespace {

// A Progress that asks to stop at once.
class StopNow : public Progress {
public:
  [[nodiscard]] bool cancelled() const override { return true; }
};

struct HandCactus {
  Mesh a = loadSample("hand.off"), b = loadSample("cactus.off");
  MergedMesh merged;
  HandCactus() {
    const MatX3d sa = computeSphereMap(a, {}, nullProgress()).sphere, sb = computeSphereMap(b, {}, nullProgress()).sphere;
    const MergeResult m = mergeSphereMaps(a, sa, b, sb, {}, nullProgress());
    if (m.status != Status::Ok) qFatal("merge failed: %s", m.message.c_str());
    merged = m.merged;
  }
};

// Whether a surface point lies strictly inside its host face or edge, or is a vertex.
bool insideHost(const SurfacePoint& p) {
  switch (p.kind) {
  case SurfacePoint::Vertex: return true;
  case SurfacePoint::Edge: return p.w(0) > 0 && p.w(1) > 0 && std::abs(p.w(0) + p.w(1) - 1) < 1e-12;
  case SurfacePoint::Face:
  default: return p.w.minCoeff() > 0 && std::abs(p.w.sum() - 1) < 1e-12;
  }
}

} // namespace

class TestOverlayRelaxation : public QObject {
  Q_OBJECT
private slots:
  void keepsBothEndsAndLowersTheDistortion() {
    const HandCactus hc;
    QVERIFY(mergedFoldProblem(hc.merged, hc.a, hc.b).empty());
    const OverlayRelaxResult r = relaxOverlay(hc.merged, hc.a, hc.b, {}, nullProgress());
    QCOMPARE(r.status, Status::Ok);
    QVERIFY(r.stats.moves > 0);
    const MergedMesh& m = r.merged;
    QVERIFY(m.F == hc.merged.F);
    QVERIFY(m.sphere == hc.merged.sphere);
    QVERIFY(m.faceA == hc.merged.faceA && m.faceB == hc.merged.faceB);
    for (int v = 0; v < hc.a.vertexCount(); ++v) QVERIFY(m.VA.row(m.aVertexToMerged[v]) == hc.a.V.row(v));
    for (int v = 0; v < hc.b.vertexCount(); ++v) QVERIFY(m.VB.row(m.bVertexToMerged[v]) == hc.b.V.row(v));
    for (int v = 0; v < m.vertexCount(); ++v) QVERIFY(insideHost(m.onA[v]) && insideHost(m.onB[v]));
    const std::string folds = mergedFoldProblem(m, hc.a, hc.b);
    QVERIFY2(folds.empty(), folds.c_str());
    const MapDistortion before = measureMapDistortion(hc.merged.VA, hc.merged.VB, hc.merged.F);
    const MapDistortion after = measureMapDistortion(m.VA, m.VB, m.F);
    qInfo("distortion mean %.3f -> %.3f, p95 %.2f -> %.2f; %d moves in %.2f s", before.mean, after.mean, before.p95,
          after.p95, r.stats.moves, r.stats.seconds);
    QVERIFY(after.mean < before.mean);
  }

  // The vertices move in groups that share no face, so the result is the same on any number of
  // threads.
  void sameResultOnOneAndTwoThreads() {
    const HandCactus hc;
    OverlayRelaxOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const OverlayRelaxResult r1 = relaxOverlay(hc.merged, hc.a, hc.b, one, nullProgress());
    const OverlayRelaxResult r2 = relaxOverlay(hc.merged, hc.a, hc.b, two, nullProgress());
    QCOMPARE(r1.stats.moves, r2.stats.moves);
    QVERIFY(r1.merged.VA == r2.merged.VA && r1.merged.VB == r2.merged.VB);
  }

  void cancelLeavesNoResult() {
    const HandCactus hc;
    StopNow stop;
    const OverlayRelaxResult r = relaxOverlay(hc.merged, hc.a, hc.b, {}, stop);
    QCOMPARE(r.status, Status::Cancelled);
    QCOMPARE(r.merged.vertexCount(), 0);
  }
};

QTEST_MAIN(TestOverlayRelaxation)
#include "test_overlay_relaxation.moc"
