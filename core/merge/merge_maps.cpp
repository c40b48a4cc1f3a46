#include "core/merge/merge_maps.h"

#include "core/common/parallel_for.h"
#include "core/merge/merged_check.h"
#include "core/merge/overlay_graph.h"
#include "core/merge/overlay_walk.h"
#include "core/merge/sphere_predicates.h"
#include "core/mesh/connectivity.h"
#include "core/sphere/certify.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>

namespace spheremorph::core {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Eigen::Vector3d row(const MatX3d& S, int i) { return S.row(i).transpose(); }

// Chord parameter u of x on the arc p -> q: x is parallel to (1-u) p + u q.
double arcParameter(const Eigen::Vector3d& x, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  const double dp = x.cross(p).norm(), dq = x.cross(q).norm();
  return dp + dq > 0 ? dp / (dp + dq) : 0.5;
}

// Projective barycentric coordinates of x in the spherical triangle (c0, c1, c2): x is parallel
// to Σ w_i c_i, so arcs map to straight segments of the flat triangle (thesis Figure 2.10).
Eigen::Vector3d sphericalBarycentric(const Eigen::Vector3d& x, const Eigen::Vector3d& c0, const Eigen::Vector3d& c1,
                                     const Eigen::Vector3d& c2) {
  Eigen::Vector3d w(x.dot(c1.cross(c2)), x.dot(c2.cross(c0)), x.dot(c0.cross(c1)));
  w = w.cwiseMax(0.0);
  const double s = w.sum();
  return s > 0 ? Eigen::Vector3d(w / s) : Eigen::Vector3d(1.0 / 3, 1.0 / 3, 1.0 / 3);
}

// Where sphere point x, located at `loc` in map (C, S), lies on that model.
SurfacePoint surfacePoint(const Eigen::Vector3d& x, const SphereLocation& loc, const Connectivity& C, const MatX3d& S) {
  SurfacePoint p;
  switch (loc.kind) {
    case SphereLocation::Vertex: p = {SurfacePoint::Vertex, loc.index, {1, 0, 0}}; break;
    case SphereLocation::Edge: {
      const double u = arcParameter(x, row(S, C.from(loc.index)), row(S, C.to(loc.index)));
      p = {SurfacePoint::Edge, loc.index, {1 - u, u, 0}};
      break;
    }
    case SphereLocation::Face: {
      const int f = loc.index;
      p = {SurfacePoint::Face, f, sphericalBarycentric(x, row(S, C.F(f, 0)), row(S, C.F(f, 1)), row(S, C.F(f, 2)))};
      break;
    }
  }
  return p;
}

// Parameter along the walked arc p1 -> p2 where it crosses the great circle through q1, q2.
double crossingParameter(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& q1,
                         const Eigen::Vector3d& q2) {
  const Eigen::Vector3d n = q1.cross(q2);
  const double d1 = n.dot(p1), d2 = n.dot(p2);
  if (d1 == d2) return 0.5;
  return std::clamp(d1 / (d1 - d2), 0.0, 1.0);
}

// Evaluates a model's per-vertex attributes at the merged vertices.
template <typename Matrix>
Matrix carry(const std::vector<SurfacePoint>& at, const Matrix& X, const MatX3i& F) {
  Matrix out(static_cast<Eigen::Index>(at.size()), X.cols());
  for (std::size_t i = 0; i < at.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = evaluateAt(at[i], X, F);
  return out;
}

void normaliseRows3(MatX3d& N) {
  for (Eigen::Index i = 0; i < N.rows(); ++i) {
    const double n = N.row(i).norm();
    if (n > 0) N.row(i) /= n;
  }
}

MatX4d carryTangents(const std::vector<SurfacePoint>& at, const MatX4d& T, const MatX3i& F) {
  MatX4d out = carry(at, T, F);
  for (Eigen::Index i = 0; i < out.rows(); ++i) {
    const double n = out.row(i).head<3>().norm();
    if (n > 0) out.row(i).head<3>() /= n;
    out(i, 3) = out(i, 3) < 0 ? -1.0 : 1.0;
  }
  return out;
}

std::string certificateProblem(const char* which, const SphereCertificate& c) {
  return std::string("the sphere map of ") + which + " is not a valid embedding (" + std::to_string(c.flipped) +
         " flipped, " + std::to_string(c.degenerate) + " degenerate faces, covers the sphere " +
         std::to_string(c.degree) + " times); compute it again";
}

} // namespace

void carryAttributes(MergedMesh& m, const Mesh& a, const Mesh& b) {
  m.VA = carry(m.onA, a.V, a.F);
  m.VB = carry(m.onB, b.V, b.F);
  m.NA = carry(m.onA, a.hasNormals() ? a.N : vertexNormals(a.V, a.F), a.F);
  m.NB = carry(m.onB, b.hasNormals() ? b.N : vertexNormals(b.V, b.F), b.F);
  normaliseRows3(m.NA);
  normaliseRows3(m.NB);
  if (a.hasUV()) m.UVA = carry(m.onA, a.UV, a.F);
  if (b.hasUV()) m.UVB = carry(m.onB, b.UV, b.F);
  if (a.hasTangents()) m.TA = carryTangents(m.onA, a.T, a.F);
  if (b.hasTangents()) m.TB = carryTangents(m.onB, b.T, b.F);
}

MergeResult mergeSphereMaps(const Mesh& a, const MatX3d& sphereA, const Mesh& b, const MatX3d& sphereB,
                            const MergeOptions& options, Progress& progress) {
  const auto t0 = Clock::now();
  MergeResult r;
  auto stop = [&](Status s, const std::string& msg) {
    r.status = s;
    r.message = msg;
    r.stats.totalSeconds = since(t0);
    logTo(options.log, LogLevel::Warning, "merge: " + msg);
    return r;
  };
  if (sphereA.rows() != a.V.rows() || sphereB.rows() != b.V.rows())
    return stop(Status::BadInput, "each sphere map needs one row per vertex of its model");
  if (a.F.rows() == 0 || b.F.rows() == 0) return stop(Status::BadInput, "both models need faces");
  Connectivity CA, CB;
  try {
    CA = buildConnectivity(a.F, a.vertexCount());
  } catch (const Error& e) {
    return stop(Status::BadInput, std::string("model A: ") + e.what());
  }
  try {
    CB = buildConnectivity(b.F, b.vertexCount());
  } catch (const Error& e) {
    return stop(Status::BadInput, std::string("model B: ") + e.what());
  }
  if (std::count(CA.twin.begin(), CA.twin.end(), -1) || std::count(CA.outgoing.begin(), CA.outgoing.end(), -1))
    return stop(Status::BadInput, "model A is not closed or has unused vertices");
  if (std::count(CB.twin.begin(), CB.twin.end(), -1) || std::count(CB.outgoing.begin(), CB.outgoing.end(), -1))
    return stop(Status::BadInput, "model B is not closed or has unused vertices");
  const SphereCertificate certA = certifySphereMap(sphereA, a.F);
  if (!certA.valid()) return stop(Status::BadInput, certificateProblem("A", certA));
  const SphereCertificate certB = certifySphereMap(sphereB, b.F);
  if (!certB.valid()) return stop(Status::BadInput, certificateProblem("B", certB));
  progress.report(0.05, "merge: walking edges");

  // Algorithm 3 both ways: A's edges over B (intersections in order along A's edges, A's vertices
  // located in B) and B's edges over A.
  auto tw = Clock::now();
  EdgeWalks WA, WB;
  parallelFor(2, options.parallel ? 2 : 1, [&](int i, int) {
    try {
      (i == 0 ? WA : WB) = i == 0 ? walkEdges(CA, sphereA, CB, sphereB, progress) : walkEdges(CB, sphereB, CA, sphereA, progress);
    } catch (const std::exception& e) {
      (i == 0 ? WA : WB).error = e.what();
    }
  });
  r.stats.walkSeconds = since(tw);
  r.stats.walkSteps = WA.steps + WB.steps;
  if (WA.cancelled || WB.cancelled || progress.cancelled()) return stop(Status::Cancelled, "cancelled");
  if (!WA.error.empty()) return stop(Status::Failed, "merge (walking A over B): " + WA.error);
  if (!WB.error.empty()) return stop(Status::Failed, "merge (walking B over A): " + WB.error);
  progress.report(0.4, "merge: building the merged topology");

  auto tb = Clock::now();
  OverlayGraph g = buildOverlayGraph(CA, sphereA, WA, CB, sphereB, WB, progress);
  r.stats.buildSeconds = since(tb);
  if (g.cancelled) return stop(Status::Cancelled, "cancelled");
  if (!g.error.empty()) return stop(Status::Failed, "merge (building the overlay): " + g.error);
  progress.report(0.7, "merge: projecting onto the models");

  // Every merged vertex on both models (Figure 2.10) and on the sphere.
  auto ta = Clock::now();
  const int nM = g.vertexCount;
  MergedMesh& m = r.merged;
  m.onA.resize(nM);
  m.onB.resize(nM);
  m.sphere.resize(nM, 3);
  for (int v = 0; v < nM; ++v) {
    const int av = g.aVertex[v], bv = g.bVertex[v];
    Eigen::Vector3d x;
    if (g.origin[v] == MergedVertexOrigin::Intersection) {
      const int wa = WA.walked[g.aEdge[v]], wb = WB.walked[g.bEdge[v]];
      const Eigen::Vector3d a1 = row(sphereA, CA.from(wa)), a2 = row(sphereA, CA.to(wa));
      const Eigen::Vector3d b1 = row(sphereB, CB.from(wb)), b2 = row(sphereB, CB.to(wb));
      const double u = crossingParameter(a1, a2, b1, b2), t = crossingParameter(b1, b2, a1, a2);
      m.onA[v] = {SurfacePoint::Edge, wa, {1 - u, u, 0}};
      m.onB[v] = {SurfacePoint::Edge, wb, {1 - t, t, 0}};
      x = ((1 - u) * a1 + u * a2).normalized();
    } else if (av >= 0) {
      x = row(sphereA, av).normalized();
      m.onA[v] = {SurfacePoint::Vertex, av, {1, 0, 0}};
      m.onB[v] = surfacePoint(row(sphereA, av), WA.location[av], CB, sphereB);
    } else {
      x = row(sphereB, bv).normalized();
      m.onB[v] = {SurfacePoint::Vertex, bv, {1, 0, 0}};
      m.onA[v] = surfacePoint(row(sphereB, bv), WB.location[bv], CA, sphereA);
    }
    m.sphere.row(v) = x.transpose();
  }
  m.F = g.F;
  m.origin = g.origin;
  m.intersections = g.intersections;
  m.aVertexToMerged.resize(a.vertexCount());
  for (int i = 0; i < a.vertexCount(); ++i) m.aVertexToMerged[i] = i;
  m.bVertexToMerged = g.bToMerged;
  m.faceA = Eigen::Map<const Eigen::VectorXi>(g.faceA.data(), static_cast<Eigen::Index>(g.faceA.size()));
  m.faceB = Eigen::Map<const Eigen::VectorXi>(g.faceB.data(), static_cast<Eigen::Index>(g.faceB.size()));

  carryAttributes(m, a, b);
  const Eigen::Index nf = m.F.rows();
  m.materialA = Eigen::VectorXi::Constant(nf, -1);
  m.materialB = Eigen::VectorXi::Constant(nf, -1);
  for (Eigen::Index f = 0; f < nf; ++f) {
    if (a.faceMaterial.size() == a.F.rows()) m.materialA(f) = a.faceMaterial(m.faceA(f));
    if (b.faceMaterial.size() == b.F.rows()) m.materialB(f) = b.faceMaterial(m.faceB(f));
  }
  m.materialsA = a.materials;
  m.materialsB = b.materials;
  r.stats.attributeSeconds = since(ta);

  // The merged mesh must be a valid closed surface, checked on every merge.
  auto tc = Clock::now();
  const std::string problem = mergedMeshProblem(m.F, nM);
  if (!problem.empty()) return stop(Status::Failed, "merge (checking the merged mesh): " + problem);
  int sphereDegenerate = 0;
  for (Eigen::Index f = 0; f < nf; ++f)
    if (sphereOrientation(&m.sphere(m.F(f, 0), 0), &m.sphere(m.F(f, 1), 0), &m.sphere(m.F(f, 2), 0)) <= 0)
      ++sphereDegenerate;
  r.stats.checkSeconds = since(tc);

  MergeStats& s = r.stats;
  s.intersections = g.intersections;
  s.sharedVertices = g.sharedVertices;
  s.aVerticesOnBEdges = g.aVerticesOnBEdges;
  s.bVerticesOnAEdges = g.bVerticesOnAEdges;
  s.sharedEdgePieces = g.sharedEdgePieces;
  s.overlayFaces = g.overlayFaces;
  s.largestPolygon = g.largestPolygon;
  s.sphereDegenerateFaces = sphereDegenerate;
  s.totalSeconds = since(t0);
  logTo(options.log, LogLevel::Info,
        "merge: " + std::to_string(nM) + " vertices, " + std::to_string(nf) + " faces, " +
            std::to_string(g.intersections) + " intersections, " + std::to_string(g.sharedVertices) +
            " shared vertices in " + std::to_string(s.totalSeconds) + " s");
  if (sphereDegenerate)
    logTo(options.log, LogLevel::Warning,
          "merge: " + std::to_string(sphereDegenerate) +
              " merged faces are too thin to keep their orientation in floating point (near-degenerate input)");
  progress.report(1.0, "merge: done");
  return r;
}

} // namespace spheremorph::core
