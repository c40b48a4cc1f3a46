#pragma once
// Checks shared by the merge tests: brute-force crossings, exact tiling of both models, and the
// invariants every merge must satisfy.
#include "core/merge/merge_maps.h"
#include "core/merge/merged_check.h"
#include "core/merge/sphere_predicates.h"
#include "core/mesh/connectivity.h"

#include <QtTest>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <set>

namespace spheremorph::test {

using namespace spheremorph::core;


inline const double* pt(const MatX3d& S, int i) { return &S(i, 0); }

// Proper crossings of every edge pair, by brute force with the same exact predicate.
inline int bruteForceCrossings(const Mesh& a, const MatX3d& SA, const Mesh& b, const MatX3d& SB) {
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

inline std::set<std::array<int, 3>> faceSet(const MatX3i& F, const std::vector<int>& map = {}) {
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

inline double meshArea(const MatX3d& V, const MatX3i& F) { return faceAreas(V, F).sum(); }

// Every merged face lies inside the face of the model it claims (positions on the model's plane,
// barycentric coordinates >= 0), and the merged faces cover the model's area exactly once.
inline void checkTiles(const MatX3d& VM, const MatX3i& FM, const Eigen::VectorXi& faceOf, const Mesh& model) {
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
inline MergeResult mergeAndCheck(const Mesh& a, const MatX3d& SA, const Mesh& b, const MatX3d& SB,
                                 bool bruteForce = true) {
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
    if (bruteForce) QCOMPARE(m.intersections, bruteForceCrossings(a, SA, b, SB));
    QCOMPARE(m.vertexCount(), a.vertexCount() + b.vertexCount() - r.stats.sharedVertices + m.intersections);
  }();
  return r;
}


} // namespace spheremorph::test
