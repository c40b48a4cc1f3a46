#include "core/merge/overlay_relaxation.h"

#include "core/merge/merge_maps.h"
#include "core/merge/merged_check.h"

#include <Eigen/LU>

#include <chrono>
#include <cmath>
#include <limits>

namespace spheremorph::core {

namespace {

using Vec3 = Eigen::Vector3d;

// The triangle's edges p1 − p0 and p2 − p0 in an orthonormal frame of its own plane; zero when
// it is degenerate in double precision.
Eigen::Matrix2d planeFrame(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  const Vec3 u = p1 - p0, v = p2 - p0;
  const double lu = u.norm();
  if (!(lu > 0)) return Eigen::Matrix2d::Zero();
  const Vec3 e1 = u / lu;
  const Vec3 n = v - v.dot(e1) * e1;
  const double ln = n.norm();
  if (!(ln > 0)) return Eigen::Matrix2d::Zero();
  Eigen::Matrix2d M;
  M << lu, v.dot(e1), 0.0, v.dot(n / ln);
  return M;
}

// The relaxation's state: the merged mesh being moved and what its energy needs.
class Relaxer {
public:
  Relaxer(const MergedMesh& merged, const Mesh& a, const Mesh& b) : m_(merged), a_(a), b_(b) {
    const Eigen::VectorXd areaA = faceAreas(m_.VA, m_.F), areaB = faceAreas(m_.VB, m_.F);
    scale_ = std::sqrt(areaA.sum() / areaB.sum());
    facesOf_.resize(static_cast<std::size_t>(m_.vertexCount()));
    for (Eigen::Index f = 0; f < m_.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) facesOf_[static_cast<std::size_t>(m_.F(f, k))].push_back(static_cast<int>(f));
  }

  // Moves vertex v on model B (onB) or A; true when it moved.
  bool relax(int v, bool onB, int steps) {
    SurfacePoint& sp = onB ? m_.onB[v] : m_.onA[v];
    const Mesh& model = onB ? b_ : a_;
    Vec3 c[3];
    if (sp.kind == SurfacePoint::Face) {
      for (int k = 0; k < 3; ++k) c[k] = model.V.row(model.F(sp.index, k));
    } else {
      const int f = sp.index / 3, k = sp.index % 3;
      c[0] = model.V.row(model.F(f, k));
      c[1] = c[2] = model.V.row(model.F(f, (k + 1) % 3));
    }
    static const double kDirections[6][3] = {{1, -1, 0}, {-1, 1, 0}, {1, 0, -1}, {-1, 0, 1}, {0, 1, -1}, {0, -1, 1}};
    const int directions = sp.kind == SurfacePoint::Face ? 6 : 2;
    MatX3d& P = onB ? m_.VB : m_.VA;
    const Vec3 start = P.row(v);
    Vec3 w = sp.w;
    double best = energy(v);
    double h = 0.25 * (sp.kind == SurfacePoint::Face ? w.minCoeff() : std::min(w(0), w(1)));
    for (int it = 0; it < steps && h > 1e-9; ++it) {
      bool improved = false;
      for (int d = 0; d < directions && !improved; ++d) {
        const Vec3 t = w + h * Vec3(kDirections[d][0], kDirections[d][1], kDirections[d][2]);
        if (!(t(0) > 0 && t(1) > 0 && (sp.kind != SurfacePoint::Face || t(2) > 0))) continue;
        P.row(v) = (t(0) * c[0] + t(1) * c[1] + t(2) * c[2]).transpose();
        const double e = energy(v);
        if (e < best && sound(v)) {
          best = e;
          w = t;
          improved = true;
        }
      }
      h *= improved ? 1.5 : 0.5;
    }
    const bool moved = w != sp.w;
    sp.w = w;
    if (moved)
      P.row(v) = (w(0) * c[0] + w(1) * c[1] + w(2) * c[2]).transpose();
    else
      P.row(v) = start.transpose();
    return moved;
  }

  MergedMesh& merged() { return m_; }

private:
  // Σ over v's merged faces of area_A · (|J|² + |J⁻¹|²), J the face's affine map A -> B.
  [[nodiscard]] double energy(int v) const {
    double e = 0;
    for (int f : facesOf_[static_cast<std::size_t>(v)]) {
      const Vec3 a0 = m_.VA.row(m_.F(f, 0)), a1 = m_.VA.row(m_.F(f, 1)), a2 = m_.VA.row(m_.F(f, 2));
      const Eigen::Matrix2d MA = planeFrame(a0, a1, a2);
      const Eigen::Matrix2d MB = scale_ * planeFrame(m_.VB.row(m_.F(f, 0)), m_.VB.row(m_.F(f, 1)), m_.VB.row(m_.F(f, 2)));
      const double dA = MA.determinant(), dB = MB.determinant();
      if (!(dA > 0 && dB > 0)) return std::numeric_limits<double>::max();
      const Eigen::Matrix2d J = MB * MA.inverse();
      e += 0.5 * dA * (J.squaredNorm() + J.inverse().squaredNorm());
    }
    return e;
  }

  // Every merged face around v is sound (exact predicates).
  [[nodiscard]] bool sound(int v) const {
    for (int f : facesOf_[static_cast<std::size_t>(v)]) {
      const Corners qa = faceCorners(a_.V, a_.F, m_.faceA(f)), qb = faceCorners(b_.V, b_.F, m_.faceB(f));
      if (!mergedFaceSound(faceCorners(m_.VA, m_.F, f), faceCorners(m_.VB, m_.F, f), faceCorners(m_.sphere, m_.F, f), qa, qb))
        return false;
    }
    return true;
  }

  MergedMesh m_;
  const Mesh &a_, &b_;
  double scale_ = 1;
  std::vector<std::vector<int>> facesOf_;
};

// Whether merged vertex v may move on model B (onB) or A: it is not one of that model's vertices.
bool movable(const MergedMesh& m, int v, bool onB) {
  const SurfacePoint& sp = onB ? m.onB[static_cast<std::size_t>(v)] : m.onA[static_cast<std::size_t>(v)];
  return sp.kind != SurfacePoint::Vertex;
}

} // namespace

OverlayRelaxResult relaxOverlay(const MergedMesh& merged, const Mesh& a, const Mesh& b,
                                const OverlayRelaxOptions& options, Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  OverlayRelaxResult r;
  Relaxer relaxer(merged, a, b);
  const int nv = merged.vertexCount();
  for (int sweep = 0; sweep < options.sweeps; ++sweep) {
    for (int v = 0; v < nv; ++v) {
      if (v % 1024 == 0) {
        progress.report((sweep + static_cast<double>(v) / nv) / options.sweeps, "relaxing the overlay");
        if (progress.cancelled()) {
          r.status = Status::Cancelled;
          r.message = "cancelled";
          return r;
        }
      }
      for (const bool onB : {true, false})
        if (movable(merged, v, onB) && relaxer.relax(v, onB, options.searchSteps)) ++r.moves;
    }
  }
  r.merged = std::move(relaxer.merged());
  carryAttributes(r.merged, a, b);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

} // namespace spheremorph::core
