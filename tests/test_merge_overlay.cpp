// The overlay of two sphere maps on exact synthetic cases: generic, degenerate (shared vertices,
// vertices on edges, collinear edges, identical maps) and checked against brute force.
#include "test_merge_checks.h"

#include "core/merge/sphere_samples.h"
#include "core/mesh/primitives.h"

using namespace spheremorph::core;
using namespace spheremorph::test;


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
    // The level-2 midpoints lie within rounding of level-1 arcs: exact predicates still give a
    // valid topology, and the merged faces still tile both models (some are only rounding-sized).
    checkTiles(r.merged.VA, r.merged.F, r.merged.faceA, a);
    checkTiles(r.merged.VB, r.merged.F, r.merged.faceB, b);
    qInfo("icosphere 1 + 2: %d merged faces, %d intersections, %d faces degenerate after rounding",
          r.merged.faceCount(), r.merged.intersections, r.stats.sphereDegenerateFaces);
  }

  void checkRejectsBrokenMeshes() {
    const Mesh o = makeOctahedron();
    QCOMPARE(mergedMeshProblem(o.F, 6), std::string());
    MatX3i open = o.F.topRows(7);
    QVERIFY(mergedMeshProblem(open, 6).find("not closed") != std::string::npos);
    MatX3i flipped = o.F;
    std::swap(flipped(0, 1), flipped(0, 2));
    QVERIFY(mergedMeshProblem(flipped, 6).find("oriented") != std::string::npos);
    MatX3i twice(16, 3);
    twice << o.F, (o.F.array() + 6).matrix();
    QVERIFY(mergedMeshProblem(twice, 12).find("2 components") != std::string::npos);
    MatX3i pinched = twice;  // glue the two octahedra at one vertex
    for (Eigen::Index f = 8; f < 16; ++f)
      for (int k = 0; k < 3; ++k)
        if (pinched(f, k) == 6) pinched(f, k) = 0;
        else if (pinched(f, k) == 11) pinched(f, k) = 6;
    QVERIFY(mergedMeshProblem(pinched, 11).find("several fans") != std::string::npos);
    MatX3i degenerate = o.F;
    degenerate(0, 1) = degenerate(0, 0);
    QVERIFY(mergedMeshProblem(degenerate, 6).find("degenerate") != std::string::npos);
    const Mesh torus = makeVoxelTorus(1);
    QVERIFY(mergedMeshProblem(torus.F, torus.vertexCount()).find("Euler characteristic 0") != std::string::npos);
    MatX3i fin(o.F.rows() + 1, 3);  // a third face on edge 0-2
    fin << o.F, 0, 2, 5;
    QVERIFY(!mergedMeshProblem(fin, 6).empty());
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
