// The compact merged mesh (issue 17): fewer faces, the two-sided bound kept at both ends, still a
// closed manifold of Euler characteristic 2, fold-free at both ends and on the sphere.
#include "core/merge/compact_merged.h"
#include "core/merge/merge_maps.h"
#include "core/merge/merged_check.h"
#include "core/sphere/sphere_map.h"
#include "support/test_support.h"

#include <QtTest>

#include <Eigen/Geometry>
#include <limits>

using namespace spheremorph::core;
using namespace spheremorph::test;

namespace {

struct Overlay {
  Mesh a, b;
  MergeResult merge;
};

MatX3d sphereOf(const Mesh& m) {
  const SphereMapResult r = computeSphereMap(m, SphereMapOptions{});
  if (r.status != Status::Ok) qFatal("sphere map failed: %s", r.message.c_str());
  return r.sphere;
}

Overlay overlay(const std::string& a, const std::string& b) {
  Overlay o{loadSample(a), loadSample(b), {}};
  o.merge = mergeSphereMaps(o.a, sphereOf(o.a), o.b, sphereOf(o.b), {});
  if (o.merge.status != Status::Ok) qFatal("merge failed: %s", o.merge.message.c_str());
  return o;
}

// Distance of p to triangle (a, b, c), by brute force over the closest-point cases.
double pointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const Eigen::Vector3d q = p - n.dot(p - a) / n.squaredNorm() * n;  // projection onto the plane
  const double u = (c - b).cross(q - b).dot(n), v = (a - c).cross(q - c).dot(n), w = (b - a).cross(q - a).dot(n);
  if (u >= 0 && v >= 0 && w >= 0) return (p - q).norm();
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [s, t] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
    const double x = std::clamp((p - s).dot(t - s) / (t - s).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (s + x * (t - s))).norm());
  }
  return best;
}

// Largest distance of a vertex of V to the surface (W, G), by brute force, over `scale`.
double bruteForceVertexDistance(const MatX3d& V, const MatX3d& W, const MatX3i& G, double scale) {
  double worst = 0;
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index f = 0; f < G.rows(); ++f)
      best = std::min(best, pointTriangleDistance(V.row(i), W.row(G(f, 0)), W.row(G(f, 1)), W.row(G(f, 2))));
    worst = std::max(worst, best);
  }
  return worst / scale;
}

// Every invariant of a compact merged mesh of `o` with bound E.
void checkCompact(const Overlay& o, const CompactResult& r, double E) {
  QCOMPARE(r.status, Status::Ok);
  QVERIFY(r.stats.compacted);
  const MergedMesh& m = r.merged;
  QVERIFY2(mergedMeshProblem(m.F, m.vertexCount()).empty(), mergedMeshProblem(m.F, m.vertexCount()).c_str());
  QVERIFY2(mergedFoldProblem(m, o.a, o.b).empty(), mergedFoldProblem(m, o.a, o.b).c_str());
  QVERIFY(m.faceCount() < o.merge.merged.faceCount());
  QCOMPARE(r.stats.facesAfter, m.faceCount());
  // Every vertex of A and of B is still there, exactly where it was, with its attributes.
  QCOMPARE(static_cast<int>(m.aVertexToMerged.size()), o.a.vertexCount());
  for (int i = 0; i < o.a.vertexCount(); ++i) QVERIFY(m.VA.row(m.aVertexToMerged[i]) == o.a.V.row(i));
  for (int i = 0; i < o.b.vertexCount(); ++i) QVERIFY(m.VB.row(m.bVertexToMerged[i]) == o.b.V.row(i));
  for (int v = 0; v < m.vertexCount(); ++v) {
    QVERIFY((evaluateAt(m.onA[v], o.a.V, o.a.F) - m.VA.row(v)).norm() < 1e-9 * boundingBoxDiagonal(o.a.V));
    QVERIFY((evaluateAt(m.onB[v], o.b.V, o.b.F) - m.VB.row(v)).norm() < 1e-9 * boundingBoxDiagonal(o.b.V));
  }
  // The bound, both ways at both ends, as reported and as measured here.
  for (const TwoSidedDistance& d : {r.stats.onA, r.stats.onB}) {
    QVERIFY(d.toModel.max <= E);
    QVERIFY(d.fromModel.max <= E);
    QVERIFY(d.toModel.max > 0);  // something bent: the bound was used, not vacuous
  }
  const TwoSidedDistance a = twoSidedDistance(m.VA, m.F, o.a.V, o.a.F, boundingBoxDiagonal(o.a.V));
  const TwoSidedDistance b = twoSidedDistance(m.VB, m.F, o.b.V, o.b.F, boundingBoxDiagonal(o.b.V));
  QCOMPARE(a.max(), r.stats.onA.max());
  QCOMPARE(b.max(), r.stats.onB.max());
}

} // namespace

class TestCompactMerged : public QObject {
  Q_OBJECT
private slots:
  // A small pair: the compact mesh's vertices checked by brute force against both models.
  void handCactus() {
    const Overlay o = overlay("hand.off", "cactus.off");
    QVERIFY2(mergedFoldProblem(o.merge.merged, o.a, o.b).empty(), mergedFoldProblem(o.merge.merged, o.a, o.b).c_str());
    CompactOptions options;
    options.maxError = 0.002;
    const CompactResult r = compactMergedMesh(o.merge.merged, o.a, o.b, options);
    checkCompact(o, r, options.maxError);
    QVERIFY(bruteForceVertexDistance(r.merged.VA, o.a.V, o.a.F, boundingBoxDiagonal(o.a.V)) <= options.maxError);
    QVERIFY(bruteForceVertexDistance(r.merged.VB, o.b.V, o.b.F, boundingBoxDiagonal(o.b.V)) <= options.maxError);
    qInfo("hand + cactus: %d -> %d merged faces (models %d + %d), ends within %.2g / %.2g", r.stats.facesBefore,
          r.stats.facesAfter, o.a.faceCount(), o.b.faceCount(), r.stats.onA.max(), r.stats.onB.max());
  }

  // A tighter bound keeps more faces, and still holds.
  void tighterBoundKeepsMore() {
    const Overlay o = overlay("hand.off", "cactus.off");
    CompactOptions loose, tight;
    loose.maxError = 0.004;
    tight.maxError = 0.0005;
    const CompactResult l = compactMergedMesh(o.merge.merged, o.a, o.b, loose);
    const CompactResult t = compactMergedMesh(o.merge.merged, o.a, o.b, tight);
    checkCompact(o, t, tight.maxError);
    QVERIFY(t.merged.faceCount() > l.merged.faceCount());
  }

  void rejectsAZeroBound() {
    const Overlay o = overlay("hand.off", "cactus.off");
    CompactOptions options;
    options.maxError = 0;
    QVERIFY_THROWS_EXCEPTION(Error, compactMergedMesh(o.merge.merged, o.a, o.b, options));
  }

  void cancels() {
    const Overlay o = overlay("hand.off", "cactus.off");
    FlagProgress progress;
    progress.cancel();
    const CompactResult r = compactMergedMesh(o.merge.merged, o.a, o.b, CompactOptions{}, progress);
    QCOMPARE(r.status, Status::Cancelled);
  }
};

QTEST_GUILESS_MAIN(TestCompactMerged)
#include "test_compact_merged.moc"
