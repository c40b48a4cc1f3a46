// The overlay of two sphere maps on exact synthetic cases: generic, degenerate (shared vertices,
// vertices on edges, collinear edges, identical maps) and checked against brute force.
#include "core/merge/merge_maps.h"
#include "core/merge/merged_check.h"
#include "core/merge/sphere_predicates.h"
#include "core/merge/sphere_samples.h"
#include "core/mesh/connectivity.h"
#include "core/mesh/primitives.h"

#include <QtTest>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <set>

using namespace spheremorph::core;

namespace {

const double* pt(const MatX3d& S, int i) { return &S(i, 0); }

// Proper crossings of every edge pair, by brute force with the same exact predicate.
int bruteForceCrossings(const Mesh& a, const MatX3d& SA, const Mesh& b, const MatX3d& SB) {
  const Connectivity ca = buildConnectivity(a.F, a.vertexCount()), cb = buildConnectivity(b.F, b.vertexCount());
  int count = 0;
  for (int e = 0; e < ca.edgeCount(); ++e) {
    const int h = ca.edgeHalfEdge[e];
    const double *p1 = pt(SA, ca.from(h)), *p2 = pt(SA, ca.to(h));
    for (int g = 0; g < cb.edgeCount(); ++g) {
      const int k = cb.edgeHalfEdge[g];
      const double *q1 = pt(SB, cb.from(k)), *q2 = pt(SB, cb.to(k));
      const int o1 = sphereOrientation(p1, p2, q1), o2 = sphereOrientation(p1, p2, q2);
      const int o3 = sphereOrientation(q1, q2, p1), o4 = sphereOrientation(q1, q2, p2);
      if (o1 != 0 && o2 == -o1 && o3 != 0 && o4 == -o3 && o4 == o1) ++count;
    }
  }
  return count;
}

std::set<std::array<int, 3>> faceSet(const MatX3i& F, const std::vector<int>& map = {}) {
  std::set<std::array<int, 3>> s;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    std::array<int, 3> t{F(f, 0), F(f, 1), F(f, 2)};
    if (!map.empty())
      for (int& x : t) x = map[x];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    s.insert(t);
  }
  return s;
}

double meshArea(const MatX3d& V, const MatX3i& F) { return faceAreas(V, F).sum(); }

// Every merged face lies inside the face of the model it claims (positions on the model's plane,
// barycentric coordinates >= 0), and the merged faces cover the model's area exactly once.
void checkTiles(const MatX3d& VM, const MatX3i& FM, const Eigen::VectorXi& faceOf, const Mesh& model) {
  const double diag = boundingBoxDiagonal(model.V);
  for (Eigen::Index f = 0; f < FM.rows(); ++f) {
    const int mf = faceOf(f);
    const Eigen::Vector3d p0 = model.V.row(model.F(mf, 0)), p1 = model.V.row(model.F(mf, 1)), p2 = model.V.row(model.F(mf, 2));
    const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
    const double area2 = n.norm();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d x = VM.row(FM(f, k));
      QVERIFY2(std::abs(n.normalized().dot(x - p0)) <= 1e-9 * diag, "merged vertex off its model face");
      const double w0 = (p1 - x).cross(p2 - x).dot(n) / (area2 * area2);
      const double w1 = (p2 - x).cross(p0 - x).dot(n) / (area2 * area2);
      const double w2 = 1.0 - w0 - w1;
      QVERIFY2(w0 >= -1e-9 && w1 >= -1e-9 && w2 >= -1e-9, "merged vertex outside its model face");
    }
    const Eigen::Vector3d q0 = VM.row(FM(f, 0)), q1 = VM.row(FM(f, 1)), q2 = VM.row(FM(f, 2));
    QVERIFY2((q1 - q0).cross(q2 - q0).dot(n) >= -1e-12 * area2 * diag * diag, "merged face flipped on its model");
  }
  const double am = meshArea(VM, FM), a = meshArea(model.V, model.F);
  QVERIFY2(std::abs(am - a) <= 1e-9 * a, qPrintable(QString("area %1 vs %2").arg(am, 0, 'g', 17).arg(a, 0, 'g', 17)));
}

// The invariants every merge must satisfy.
MergeResult mergeAndCheck(const Mesh& a, const MatX3d& SA, const Mesh& b, const MatX3d& SB) {
  MergeResult r = mergeSphereMaps(a, SA, b, SB, {});
  if (r.status != Status::Ok) qWarning("%s", r.message.c_str());
  [&] {
    QCOMPARE(r.status, Status::Ok);
    const MergedMesh& m = r.merged;
    QCOMPARE(mergedMeshProblem(m.F, m.vertexCount()), std::string());
    QCOMPARE(r.stats.sphereDegenerateFaces, 0);
    QCOMPARE(int(m.aVertexToMerged.size()), a.vertexCount());
    QCOMPARE(int(m.bVertexToMerged.size()), b.vertexCount());
    for (int i = 0; i < a.vertexCount(); ++i) QVERIFY(m.VA.row(m.aVertexToMerged[i]) == a.V.row(i));
    for (int i = 0; i < b.vertexCount(); ++i) QVERIFY(m.VB.row(m.bVertexToMerged[i]) == b.V.row(i));
    checkTiles(m.VA, m.F, m.faceA, a);
    checkTiles(m.VB, m.F, m.faceB, b);
    QCOMPARE(m.intersections, bruteForceCrossings(a, SA, b, SB));
    QCOMPARE(m.vertexCount(), a.vertexCount() + b.vertexCount() - r.stats.sharedVertices + m.intersections);
  }();
  return r;
}

} // namespace

class TestMergeOverlay : public QObject {
  Q_OBJECT
private slots:
  void orientationConvention() {
    const Eigen::Vector3d x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    QCOMPARE(sphereOrientation(x, y, z), 1);
    QCOMPARE(sphereOrientation(y, x, z), -1);
    QCOMPARE(sphereOrientation(x, y, Eigen::Vector3d(0.5, 0.5, 0)), 0);
  }

  void samplesAreValidMaps() {
    for (const Mesh& m : {makeUvSphere(4, 8), makeUvSphere(5, 7), makeRandomSphereHull(200, 1)}) {
      QCOMPARE(mergedMeshProblem(m.F, m.vertexCount()), std::string());
      QVERIFY(signedVolume(m.V, m.F) > 0);
      for (Eigen::Index f = 0; f < m.F.rows(); ++f)
        QCOMPARE(sphereOrientation(pt(m.V, m.F(f, 0)), pt(m.V, m.F(f, 1)), pt(m.V, m.F(f, 2))), 1);
    }
  }

  void identicalMapsGiveTheModel() {
    for (const Mesh& a : {makeIcosphere(2), makeRandomSphereHull(300, 7), makeOctahedron()}) {
      const MatX3d S = centralProjection(a.V);
      const MergeResult r = mergeAndCheck(a, S, a, S);
      const MergedMesh& m = r.merged;
      QCOMPARE(m.vertexCount(), a.vertexCount());
      QCOMPARE(m.intersections, 0);
      QCOMPARE(r.stats.sharedVertices, a.vertexCount());
      QCOMPARE(m.faceCount(), a.faceCount());
      QVERIFY(faceSet(m.F) == faceSet(a.F));
      QVERIFY(m.VA == a.V);
      QVERIFY(m.VB == a.V);
      for (int i = 0; i < a.vertexCount(); ++i) QCOMPARE(m.bVertexToMerged[i], i);
    }
  }

  void identicalMapsDifferentlyNumbered() {
    const Mesh a = makeIcosphere(2);
    // B: the same mesh with its vertices in reverse order.
    Mesh b = a;
    const int n = a.vertexCount();
    std::vector<int> perm(n);
    for (int i = 0; i < n; ++i) perm[i] = n - 1 - i;
    for (int i = 0; i < n; ++i) b.V.row(perm[i]) = a.V.row(i);
    for (Eigen::Index f = 0; f < a.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) b.F(f, k) = perm[a.F(f, k)];
    const MergeResult r = mergeAndCheck(a, centralProjection(a.V), b, centralProjection(b.V));
    QCOMPARE(r.merged.vertexCount(), n);
    QVERIFY(faceSet(r.merged.F) == faceSet(a.F));
    for (int i = 0; i < n; ++i) QCOMPARE(r.merged.bVertexToMerged[perm[i]], i);
  }

  void rotatedCopiesAreGeneric() {
    const Mesh a = makeIcosphere(2);
    const Mesh b = rotatedMesh(a, rotationMatrix({0.3, -0.5, 0.8}, 0.37));
    const MergeResult r = mergeAndCheck(a, centralProjection(a.V), b, centralProjection(b.V));
    QCOMPARE(r.stats.sharedVertices, 0);
    QVERIFY(r.merged.intersections > a.faceCount());
  }

  void randomHullsMatchBruteForce() {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      const Mesh a = makeRandomSphereHull(150 + 40 * seed, seed), b = makeRandomSphereHull(400 - 50 * seed, 100 + seed);
      const MergeResult r = mergeAndCheck(a, a.V, b, b.V);
      QVERIFY(r.merged.intersections > 0);
      // B's vertices fall inside A's faces: their merged position on A is inside (checked by tiles).
      QCOMPARE(r.stats.sharedVertices, 0);
    }
  }

  void octahedronVersusTetrahedronVerticesOnEdges() {
    // The regular tetrahedron's edges pass exactly through the octahedron's vertices.
    const Mesh a = makeOctahedron(), b = makeTetrahedron();
    const MergeResult r = mergeAndCheck(a, centralProjection(a.V), b, centralProjection(b.V));
    QCOMPARE(r.stats.aVerticesOnBEdges, 6);
    for (int i = 0; i < 6; ++i) QCOMPARE(int(r.merged.onB[i].kind), int(SurfacePoint::Edge));
    // and the other way round
    const MergeResult s = mergeAndCheck(b, centralProjection(b.V), a, centralProjection(a.V));
    QCOMPARE(s.stats.bVerticesOnAEdges, 6);
    QCOMPARE(s.merged.vertexCount(), r.merged.vertexCount());
    QCOMPARE(s.merged.faceCount(), r.merged.faceCount());
  }

  void octahedronInsideUvSphereCollinear() {
    // Every octahedron vertex is a UV-sphere vertex and every octahedron edge runs along UV
    // edges: the merged mesh is the UV sphere itself.
    const Mesh a = makeOctahedron(), b = makeUvSphere(4, 8);
    for (int pass = 0; pass < 2; ++pass) {
      const Mesh& p = pass ? b : a;
      const Mesh& q = pass ? a : b;
      const MergeResult r = mergeAndCheck(p, p.V, q, q.V);
      QCOMPARE(r.merged.intersections, 0);
      QCOMPARE(r.stats.sharedVertices, 6);
      QCOMPARE(r.merged.vertexCount(), b.vertexCount());
      QVERIFY(r.stats.sharedEdgePieces > 0);
      const std::vector<int>& bToM = pass ? r.merged.aVertexToMerged : r.merged.bVertexToMerged;
      QVERIFY(faceSet(r.merged.F) == faceSet(b.F, bToM));
    }
  }

  void sharedPolesDifferentFans() {
    // Poles shared, different meridians; the 6-segment sphere's equator runs along the octahedron's.
    const Mesh u5 = makeUvSphere(5, 5), u7 = makeUvSphere(6, 7), u6 = makeUvSphere(4, 6), o = makeOctahedron();
    mergeAndCheck(u5, u5.V, u7, u7.V);
    mergeAndCheck(u7, u7.V, u5, u5.V);
    const MergeResult r = mergeAndCheck(u6, u6.V, o, o.V);
    QVERIFY(r.stats.sharedVertices >= 4);
    QVERIFY(r.stats.sharedEdgePieces > 0);
    mergeAndCheck(o, o.V, u6, u6.V);
  }

  void nestedIcospheres() {
    // Level 1 and level 2 share the 42 level-1 vertices exactly.
    const Mesh a = makeIcosphere(1), b = makeIcosphere(2);
    const MergeResult r = mergeSphereMaps(a, a.V, b, b.V, {});
    QCOMPARE(r.status, Status::Ok);
    QCOMPARE(mergedMeshProblem(r.merged.F, r.merged.vertexCount()), std::string());
    QCOMPARE(r.stats.sharedVertices, a.vertexCount());
    QCOMPARE(r.merged.intersections, bruteForceCrossings(a, a.V, b, b.V));
    qInfo("icosphere 1 + 2: %d merged faces, %d intersections, %d faces degenerate after rounding",
          r.merged.faceCount(), r.merged.intersections, r.stats.sphereDegenerateFaces);
  }

  void invalidMapIsRejected() {
    const Mesh a = makeIcosphere(1);
    MatX3d S = a.V;
    S.row(0) = -S.row(0);  // folds the faces around vertex 0
    const MergeResult r = mergeSphereMaps(a, S, a, a.V, {});
    QCOMPARE(r.status, Status::BadInput);
    QVERIFY(r.message.find("sphere map of A") != std::string::npos);
  }

  void cancelStops() {
    const Mesh a = makeIcosphere(3), b = rotatedMesh(a, rotationMatrix({1, 2, 3}, 0.2));
    FlagProgress p;
    p.cancel();
    const MergeResult r = mergeSphereMaps(a, a.V, b, b.V, {}, p);
    QCOMPARE(r.status, Status::Cancelled);
  }
};

QTEST_GUILESS_MAIN(TestMergeOverlay)
#include "test_merge_overlay.moc"
