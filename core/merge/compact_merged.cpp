#include "core/merge/compact_merged.h"

#include "core/merge/merged_check.h"
#include "core/mesh/cgal_surface_mesh.h"

#include <CGAL/Polyhedral_envelope.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <optional>
#include <vector>

namespace spheremorph::core {
namespace {

namespace SMS = CGAL::Surface_mesh_simplification;
using Point = CgalKernel::Point_3;
using VertexIndex = CgalSurfaceMesh::Vertex_index;
using Envelope = CGAL::Polyhedral_envelope<CgalKernel>;
using Vec3 = Eigen::Vector3d;

// A symmetric 4x4 plane quadric.
using Quadric = Eigen::Matrix4d;

// The sum over a vertex's faces of area · (plane distance)², positions V, scaled by 1 / scale².
std::vector<Quadric> planeQuadrics(const MatX3d& V, const MatX3i& F, double scale) {
  std::vector<Quadric> Q(static_cast<std::size_t>(V.rows()), Quadric::Zero());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Vec3 a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Vec3 n2 = (b - a).cross(c - a);
    const double twiceArea = n2.norm();
    if (twiceArea == 0) continue;
    Eigen::Vector4d plane;
    plane << n2 / twiceArea, -n2.dot(a) / twiceArea;
    const Quadric K = (0.5 * twiceArea / (scale * scale)) * plane * plane.transpose();
    for (int k = 0; k < 3; ++k) Q[static_cast<std::size_t>(F(f, k))] += K;
  }
  return Q;
}

double quadricError(const Quadric& Q, const Vec3& p) {
  const Eigen::Vector4d x(p.x(), p.y(), p.z(), 1.0);
  return std::max(0.0, x.dot(Q * x));
}

// One collapse as decided: the vertex whose merged identity disappears and the one that stays.
struct Decision {
  VertexIndex v0, v1;      // the profile's edge
  VertexIndex removed, kept;
  double cost = 0;
};

// Everything the SMS policies share: the mesh, the identities and quadrics of its vertices, the
// faces and envelopes of both models.
struct Context {
  const MergedMesh& merged;
  const Mesh& a;
  const Mesh& b;
  CgalSurfaceMesh& sm;
  std::vector<int> identity;            // per Surface_mesh vertex: the merged vertex it is
  std::vector<Quadric> QA, QB;          // per Surface_mesh vertex
  const Envelope* envelopeA = nullptr;
  const Envelope* envelopeB = nullptr;
  double limitA = 0, limitB = 0;        // the envelopes' widths
  Decision last;                        // the decision of the latest placement
  Progress* progress = nullptr;
  bool cancelled = false;
  long long selected = 0;               // edges popped so far (for the progress)

  [[nodiscard]] bool removable(VertexIndex v) const {
    return merged.origin[static_cast<std::size_t>(identity[v.idx()])] == MergedVertexOrigin::Intersection;
  }
  [[nodiscard]] Vec3 posA(VertexIndex v) const { return merged.VA.row(identity[v.idx()]); }
  [[nodiscard]] Vec3 posB(VertexIndex v) const { return merged.VB.row(identity[v.idx()]); }
  [[nodiscard]] Vec3 onSphere(VertexIndex v) const { return merged.sphere.row(identity[v.idx()]); }

  // True when every face around v has one material on A and one on B.
  [[nodiscard]] bool insideOneMaterial(VertexIndex v) const {
    if (merged.materialA.size() == 0 && merged.materialB.size() == 0) return true;
    int ma = -2, mb = -2;
    for (auto h : CGAL::halfedges_around_target(v, sm)) {
      const auto f = static_cast<Eigen::Index>(sm.face(h).idx());
      const int fa = merged.materialA.size() ? merged.materialA(f) : -1, fb = merged.materialB.size() ? merged.materialB(f) : -1;
      if ((ma != -2 && fa != ma) || (mb != -2 && fb != mb)) return false;
      ma = fa;
      mb = fb;
    }
    return true;
  }

  // The cheaper of the two half-edge collapses of edge (v0, v1) whose removed vertex may go, or none.
  [[nodiscard]] std::optional<Decision> decide(VertexIndex v0, VertexIndex v1) const {
    std::optional<Decision> best;
    for (const auto& [removed, kept] : {std::pair{v0, v1}, std::pair{v1, v0}}) {
      if (!removable(removed) || !insideOneMaterial(removed)) continue;
      const double cost = quadricError(QA[removed.idx()] + QA[kept.idx()], posA(kept)) +
                          quadricError(QB[removed.idx()] + QB[kept.idx()], posB(kept));
      if (!best || cost < best->cost) best = Decision{v0, v1, removed, kept, cost};
    }
    return best;
  }

  // True when every face around `removed` that survives the collapse stays sound with `kept` in its place.
  [[nodiscard]] bool collapseKeepsFacesSound(const Decision& d) const {
    std::vector<std::pair<std::array<VertexIndex, 3>, std::size_t>> changed;  // new corners, face
    for (auto h : CGAL::halfedges_around_target(d.removed, sm)) {
      const auto f = sm.face(h);
      std::array<VertexIndex, 3> c{};
      int k = 0;
      bool touchesKept = false;
      for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
        touchesKept = touchesKept || v == d.kept;
        c[static_cast<std::size_t>(k++)] = v == d.removed ? d.kept : v;
      }
      if (!touchesKept) changed.emplace_back(c, static_cast<std::size_t>(f.idx()));  // else the collapse removes it
    }
    // The point that goes must stay within the bound of the faces that replace it, at both ends
    // (a necessary condition of the two-sided bound, and cheaper to test than the envelopes).
    if (!nearFan(changed, posA(d.removed), &Context::posA, limitA) || !nearFan(changed, posB(d.removed), &Context::posB, limitB))
      return false;
    for (const auto& [c, face] : changed)
      if (!faceSound(c, face)) return false;
    for (const auto& [c, face] : changed)  // the envelopes last: they cost the most
      if (!insideEnvelopes(c, face)) return false;
    return true;
  }

  // True when p is within `limit` of one of the triangles `fan` at the positions `pos` gives.
  template <typename Fan>
  [[nodiscard]] bool nearFan(const Fan& fan, const Vec3& p, Vec3 (Context::*pos)(VertexIndex) const, double limit) const {
    const auto point = [](const Vec3& x) { return Point(x.x(), x.y(), x.z()); };
    for (const auto& [c, face] : fan) {
      const CgalKernel::Triangle_3 t(point((this->*pos)(c[0])), point((this->*pos)(c[1])), point((this->*pos)(c[2])));
      if (CGAL::squared_distance(point(p), t) <= limit * limit) return true;
    }
    return false;
  }

  // True when the face with corners c is neither degenerate nor turned at either end or on the sphere.
  [[nodiscard]] bool faceSound(const std::array<VertexIndex, 3>& c, std::size_t face) const {
    const auto f = static_cast<Eigen::Index>(face);
    return mergedFaceSound({posA(c[0]), posA(c[1]), posA(c[2])}, {posB(c[0]), posB(c[1]), posB(c[2])},
                           {onSphere(c[0]), onSphere(c[1]), onSphere(c[2])}, faceCorners(a.V, a.F, merged.faceA(f)),
                           faceCorners(b.V, b.F, merged.faceB(f)));
  }

  // True when the face with corners c lies in the envelopes of A and of B.
  [[nodiscard]] bool insideEnvelopes(const std::array<VertexIndex, 3>& c, std::size_t face) const {
    const std::array<Vec3, 3> pa{posA(c[0]), posA(c[1]), posA(c[2])}, pb{posB(c[0]), posB(c[1]), posB(c[2])};
    const auto point = [](const Vec3& p) { return Point(p.x(), p.y(), p.z()); };
    const int fa = merged.faceA(static_cast<Eigen::Index>(face)), fb = merged.faceB(static_cast<Eigen::Index>(face));
    // A triangle whose corners all lie in the closed face it lies over is part of the model: no envelope test.
    const bool onFaceA = insideFace(merged.onA, a, c, fa), onFaceB = insideFace(merged.onB, b, c, fb);
    return (onFaceA || (*envelopeA)(point(pa[0]), point(pa[1]), point(pa[2]))) &&
           (onFaceB || (*envelopeB)(point(pb[0]), point(pb[1]), point(pb[2])));
  }

  // True when the surface points `on` of the corners c all lie in the closed face f of model m.
  [[nodiscard]] bool insideFace(const std::vector<SurfacePoint>& on, const Mesh& m, const std::array<VertexIndex, 3>& c, int f) const {
    const auto ofFace = [&](int v) { return m.F(f, 0) == v || m.F(f, 1) == v || m.F(f, 2) == v; };
    for (VertexIndex v : c) {
      const SurfacePoint& p = on[static_cast<std::size_t>(identity[v.idx()])];
      const bool inside = p.kind == SurfacePoint::Vertex ? ofFace(p.index)
                          : p.kind == SurfacePoint::Face ? p.index == f
                                                         : ofFace(m.F(p.index / 3, p.index % 3)) && ofFace(m.F(p.index / 3, (p.index % 3 + 1) % 3));
      if (!inside) return false;
    }
    return true;
  }
};

// SMS placement: the kept vertex's own position (a half-edge collapse), or none when neither end
// of the edge may go.
struct Placement {
  Context* ctx;
  template <typename Profile>
  boost::optional<Point> operator()(const Profile& profile) const {
    const auto d = ctx->decide(profile.v0(), profile.v1());
    if (!d) return boost::none;
    ctx->last = *d;
    return ctx->sm.point(d->kept);
  }
};

// SMS cost: the quadric error of the decided collapse at both ends.
struct Cost {
  Context* ctx;
  template <typename Profile>
  boost::optional<double> operator()(const Profile& profile, const boost::optional<Point>& placement) const {
    if (!placement) return boost::none;
    const auto d = ctx->decide(profile.v0(), profile.v1());
    return d ? boost::optional<double>(d->cost) : boost::none;
  }
};

// SMS filter, asked just before a collapse: the exact checks and the envelopes.
struct Filter {
  Context* ctx;
  template <typename Profile>
  boost::optional<Point> operator()(const Profile& profile, boost::optional<Point> placement) const {
    if (!placement) return boost::none;
    const Decision& d = ctx->last;
    if (d.v0 != profile.v0() || d.v1 != profile.v1()) return boost::none;
    return ctx->collapseKeepsFacesSound(d) ? placement : boost::none;
  }
};

// SMS stop predicate: only the user's cancel stops before the queue is empty.
struct StopOnCancel {
  Context* ctx;
  template <typename Profile>
  bool operator()(const double&, const Profile&, std::size_t, std::size_t) const {
    return ctx->cancelled;
  }
};

// SMS visitor: carries the identity and the quadrics over to the surviving vertex, reports progress.
struct Visitor : SMS::Edge_collapse_visitor_base<CgalSurfaceMesh> {
  Context* ctx;
  int identity = -1;
  Quadric qa = Quadric::Zero(), qb = Quadric::Zero();
  explicit Visitor(Context* c) : ctx(c) {}
  template <typename Profile>
  void OnSelected(const Profile&, boost::optional<double>, std::size_t initial, std::size_t) {
    if ((++ctx->selected & 1023) != 0) return;
    ctx->progress->report(std::min(0.99, static_cast<double>(ctx->selected) / static_cast<double>(initial)), "Compacting the merged mesh");
    ctx->cancelled = ctx->progress->cancelled();
  }
  template <typename Profile>
  void OnCollapsing(const Profile&, const boost::optional<Point>&) {
    const Decision& d = ctx->last;
    identity = ctx->identity[d.kept.idx()];
    qa = ctx->QA[d.removed.idx()] + ctx->QA[d.kept.idx()];
    qb = ctx->QB[d.removed.idx()] + ctx->QB[d.kept.idx()];
  }
  template <typename Profile>
  void OnCollapsed(const Profile&, VertexIndex v) {
    ctx->identity[v.idx()] = identity;
    ctx->QA[v.idx()] = qa;
    ctx->QB[v.idx()] = qb;
  }
};

// The merged mesh made of the surviving vertices (in their original order) and faces.
MergedMesh extract(const MergedMesh& m, const CgalSurfaceMesh& sm, const std::vector<int>& identity) {
  std::vector<int> newIndex(static_cast<std::size_t>(m.vertexCount()), -1), kept;
  for (VertexIndex v : sm.vertices()) newIndex[static_cast<std::size_t>(identity[v.idx()])] = 0;
  for (int i = 0; i < m.vertexCount(); ++i)
    if (newIndex[static_cast<std::size_t>(i)] == 0) {
      newIndex[static_cast<std::size_t>(i)] = static_cast<int>(kept.size());
      kept.push_back(i);
    }
  std::vector<int> faces;
  for (auto f : sm.faces()) faces.push_back(static_cast<int>(f.idx()));
  std::sort(faces.begin(), faces.end());
  MergedMesh out;
  const auto rows = [&](const auto& X) {
    using Matrix = std::decay_t<decltype(X)>;
    if (X.rows() == 0) return Matrix();
    Matrix Y(static_cast<Eigen::Index>(kept.size()), X.cols());
    for (std::size_t i = 0; i < kept.size(); ++i) Y.row(static_cast<Eigen::Index>(i)) = X.row(kept[i]);
    return Y;
  };
  out.VA = rows(m.VA), out.VB = rows(m.VB), out.NA = rows(m.NA), out.NB = rows(m.NB);
  out.UVA = rows(m.UVA), out.UVB = rows(m.UVB), out.TA = rows(m.TA), out.TB = rows(m.TB), out.sphere = rows(m.sphere);
  out.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  const auto faceRows = [&](const Eigen::VectorXi& X) {
    if (X.size() == 0) return Eigen::VectorXi();
    Eigen::VectorXi Y(static_cast<Eigen::Index>(faces.size()));
    for (std::size_t i = 0; i < faces.size(); ++i) Y(static_cast<Eigen::Index>(i)) = X(faces[i]);
    return Y;
  };
  for (std::size_t i = 0; i < faces.size(); ++i) {
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(CgalSurfaceMesh::Face_index(static_cast<CgalSurfaceMesh::size_type>(faces[i]))), sm))
      out.F(static_cast<Eigen::Index>(i), k++) = newIndex[static_cast<std::size_t>(identity[v.idx()])];
  }
  out.faceA = faceRows(m.faceA), out.faceB = faceRows(m.faceB);
  out.materialA = faceRows(m.materialA), out.materialB = faceRows(m.materialB);
  out.materialsA = m.materialsA, out.materialsB = m.materialsB;
  for (int v : m.aVertexToMerged) out.aVertexToMerged.push_back(newIndex[static_cast<std::size_t>(v)]);
  for (int v : m.bVertexToMerged) out.bVertexToMerged.push_back(newIndex[static_cast<std::size_t>(v)]);
  for (int i : kept) {
    out.onA.push_back(m.onA[static_cast<std::size_t>(i)]);
    out.onB.push_back(m.onB[static_cast<std::size_t>(i)]);
    out.origin.push_back(m.origin[static_cast<std::size_t>(i)]);
    out.intersections += m.origin[static_cast<std::size_t>(i)] == MergedVertexOrigin::Intersection ? 1 : 0;
  }
  return out;
}

// The polyhedral envelope of a model's surface, `width` wide.
Envelope envelopeOf(const Mesh& m, double width) {
  std::vector<Point> points;
  points.reserve(static_cast<std::size_t>(m.V.rows()));
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) points.emplace_back(m.V(i, 0), m.V(i, 1), m.V(i, 2));
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(static_cast<std::size_t>(m.F.rows()));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) triangles.push_back({m.F(f, 0), m.F(f, 1), m.F(f, 2)});
  return Envelope(points, triangles, width);
}

// One simplification with envelopes of width `envelope` times each diagonal; nullopt when cancelled.
std::optional<MergedMesh> simplify(const MergedMesh& merged, const Mesh& a, const Mesh& b, double envelope, Progress& progress) {
  CgalSurfaceMesh sm = toCgalSurfaceMesh(merged.VA, merged.F);
  const double diagA = boundingBoxDiagonal(a.V), diagB = boundingBoxDiagonal(b.V);
  const Envelope envelopeA = envelopeOf(a, envelope * diagA), envelopeB = envelopeOf(b, envelope * diagB);
  Context ctx{merged, a, b, sm, {}, planeQuadrics(merged.VA, merged.F, diagA), planeQuadrics(merged.VB, merged.F, diagB),
              &envelopeA, &envelopeB, envelope * diagA, envelope * diagB, {}, &progress};
  ctx.identity.resize(static_cast<std::size_t>(merged.vertexCount()));
  for (int i = 0; i < merged.vertexCount(); ++i) ctx.identity[static_cast<std::size_t>(i)] = i;
  Visitor visitor(&ctx);
  SMS::edge_collapse(sm, StopOnCancel{&ctx},
                     CGAL::parameters::get_cost(Cost{&ctx}).get_placement(Placement{&ctx}).filter(Filter{&ctx}).visitor(visitor));
  if (ctx.cancelled || progress.cancelled()) return std::nullopt;
  return extract(merged, sm, ctx.identity);
}

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

CompactResult compactMergedMesh(const MergedMesh& merged, const Mesh& a, const Mesh& b, const CompactOptions& options,
                                Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  CompactResult r;
  r.stats.facesBefore = merged.faceCount();
  r.stats.verticesBefore = merged.vertexCount();
  if (!(options.maxError > 0)) throw Error(Status::BadInput, "the merged mesh's error bound must be positive");
  const double diagA = boundingBoxDiagonal(a.V), diagB = boundingBoxDiagonal(b.V);
  double envelope = options.maxError;
  for (int attempt = 1; attempt <= 3 && !r.stats.compacted; ++attempt, envelope *= 0.5) {
    SubProgress sub(progress, (attempt - 1) / 3.0, attempt / 3.0);
    auto t = std::chrono::steady_clock::now();
    std::optional<MergedMesh> simplified = simplify(merged, a, b, envelope, sub);
    r.stats.simplifySeconds += secondsSince(t);
    if (!simplified) {
      r.status = Status::Cancelled;
      r.message = "compacting the merged mesh was cancelled";
      return r;
    }
    r.stats.attempts = attempt;
    if (const std::string problem = mergedMeshProblem(simplified->F, simplified->vertexCount()); !problem.empty()) {
      r.status = Status::Failed;
      r.message = "the compact merged mesh is broken: " + problem;
      return r;
    }
    if (const std::string problem = mergedFoldProblem(*simplified, a, b); !problem.empty()) {
      r.status = Status::Failed;
      r.message = "the compact merged mesh folds: " + problem;
      return r;
    }
    t = std::chrono::steady_clock::now();
    r.stats.onA = twoSidedDistance(simplified->VA, simplified->F, a.V, a.F, diagA, options.threads);
    r.stats.onB = twoSidedDistance(simplified->VB, simplified->F, b.V, b.F, diagB, options.threads);
    r.stats.measureSeconds += secondsSince(t);
    if (r.stats.onA.max() <= options.maxError && r.stats.onB.max() <= options.maxError) {
      r.stats.compacted = true;
      r.stats.envelope = envelope;
      r.merged = std::move(*simplified);
    }
  }
  if (!r.stats.compacted) {
    r.merged = merged;
    r.stats.onA = r.stats.onB = {};
  }
  r.stats.facesAfter = r.merged.faceCount();
  r.stats.verticesAfter = r.merged.vertexCount();
  r.stats.seconds = secondsSince(start);
  char line[256];
  std::snprintf(line, sizeof line, "compact merged mesh: %d -> %d faces in %d attempt(s), %.1f s; ends within %.2g / %.2g of the diagonal%s",
                r.stats.facesBefore, r.stats.facesAfter, r.stats.attempts, r.stats.seconds, r.stats.onA.max(), r.stats.onB.max(),
                r.stats.compacted ? "" : " (bound missed: the exact overlay is kept)");
  logTo(options.log, LogLevel::Info, line);
  progress.report(1.0, "Compacting the merged mesh");
  return r;
}

} // namespace spheremorph::core
