#include "core/merge/overlay_relaxation.h"

#include "core/merge/merge_maps.h"
#include "core/merge/merged_check.h"
#include "core/common/parallel_for.h"
#include "core/sphere/sphere_geometry.h"

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <span>

namespace spheremorph::core {

namespace {

using Vec3 = Eigen::Vector3d;

// What the cotangent formula needs of a triangle p0 p1 p2.
struct CornerDots {
  double twiceArea = 0;
  Vec3 dot;       // u_i · v_i, u_i and v_i the two edges leaving corner i (cot θ_i = dot_i / twiceArea)
  Vec3 opposite;  // |edge opposite corner i|²
};

CornerDots cornerDots(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  const Vec3 e0 = p2 - p1, e1 = p0 - p2, e2 = p1 - p0;  // e_i opposite corner i
  CornerDots c;
  c.twiceArea = e2.cross(-e1).norm();
  c.dot = Vec3(-e2.dot(e1), -e0.dot(e2), -e1.dot(e0));
  c.opposite = Vec3(e0.squaredNorm(), e1.squaredNorm(), e2.squaredNorm());
  return c;
}

// The symmetric Dirichlet energy area_A·(|J|² + |J⁻¹|²) of the affine map J from triangle A onto
// triangle B scaled by √s2, from the cotangent formula area_A·|J|² = ½ Σ_i cot θ_i^A·|b_i|² (b_i
// B's edge opposite corner i) and its mirror for J⁻¹; infinite for a degenerate triangle. No
// square roots beyond the two areas: 2–3 times faster than the singular values.
double symmetricDirichlet(const CornerDots& A, const CornerDots& B, double s2) {
  if (!(A.twiceArea > 0 && B.twiceArea > 0)) return std::numeric_limits<double>::infinity();
  const double areaRatio = A.twiceArea / (s2 * B.twiceArea);
  return s2 * A.dot.dot(B.opposite) / (2.0 * A.twiceArea) + areaRatio * B.dot.dot(A.opposite) / (2.0 * B.twiceArea);
}

// The merged faces around vertex v (in increasing order).
std::span<const int> facesAround(const VertexStars& stars, int v) {
  const auto first = static_cast<std::size_t>(stars.start[static_cast<std::size_t>(v)]);
  const auto last = static_cast<std::size_t>(stars.start[static_cast<std::size_t>(v) + 1]);
  return {stars.face.data() + first, last - first};
}

// The corners of a surface point's host on `model`: its face's three, or its edge's two with the
// second repeated (the point's third weight is then 0).
std::array<Vec3, 3> hostCorners(const SurfacePoint& sp, const Mesh& model) {
  if (sp.kind == SurfacePoint::Face)
    return {model.V.row(model.F(sp.index, 0)), model.V.row(model.F(sp.index, 1)), model.V.row(model.F(sp.index, 2))};
  const int f = sp.index / 3, k = sp.index % 3;
  const Vec3 second = model.V.row(model.F(f, (k + 1) % 3));
  return {model.V.row(model.F(f, k)), second, second};
}

// The relaxation's state: the merged mesh being moved and what its energy needs.
class Relaxer {
public:
  Relaxer(const MergedMesh& merged, const Mesh& a, const Mesh& b, const VertexStars& stars)
      : m_(merged), a_(a), b_(b), stars_(stars) {
    scale2_ = faceAreas(m_.VA, m_.F).sum() / faceAreas(m_.VB, m_.F).sum();
  }

  // Moves vertex v on model B (onB) or A; true when it moved.
  bool relax(int v, bool onB, int steps) {
    SurfacePoint& sp = onB ? m_.onB[v] : m_.onA[v];
    const std::array<Vec3, 3> c = hostCorners(sp, onB ? b_ : a_);
    static const double kDirections[6][3] = {{1, -1, 0}, {-1, 1, 0}, {1, 0, -1}, {-1, 0, 1}, {0, 1, -1}, {0, -1, 1}};
    const int directions = sp.kind == SurfacePoint::Face ? 6 : 2;
    MatX3d& P = onB ? m_.VB : m_.VA;
    const Vec3 start = P.row(v);
    Vec3 w = sp.w;
    const std::vector<CornerDots> fixed = fixedSide(v, onB);
    double best = energy(v, onB, fixed);
    double h = 0.25 * (sp.kind == SurfacePoint::Face ? w.minCoeff() : std::min(w(0), w(1)));
    for (int it = 0; it < steps && h > 1e-9; ++it) {
      bool improved = false;
      for (int d = 0; d < directions && !improved; ++d) {
        const Vec3 t = w + h * Vec3(kDirections[d][0], kDirections[d][1], kDirections[d][2]);
        if (!(t(0) > 0 && t(1) > 0 && (sp.kind != SurfacePoint::Face || t(2) > 0))) continue;
        P.row(v) = (t(0) * c[0] + t(1) * c[1] + t(2) * c[2]).transpose();
        const double e = energy(v, onB, fixed);
        if (e < best && sound(v, onB)) {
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
  // Σ over v's merged faces of their symmetric Dirichlet energy (B scaled to A's area).
  [[nodiscard]] double energy(int v, bool onB, const std::vector<CornerDots>& fixed) const {
    double e = 0;
    const MatX3d& P = onB ? m_.VB : m_.VA;
    const std::span<const int> faces = facesAround(stars_, v);
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const int f = faces[i];
      const CornerDots moving = cornerDots(P.row(m_.F(f, 0)), P.row(m_.F(f, 1)), P.row(m_.F(f, 2)));
      e += onB ? symmetricDirichlet(fixed[i], moving, scale2_) : symmetricDirichlet(moving, fixed[i], scale2_);
    }
    return e;
  }

  // The corner dots of v's merged faces on the model v does not move on.
  [[nodiscard]] std::vector<CornerDots> fixedSide(int v, bool onB) const {
    const MatX3d& P = onB ? m_.VA : m_.VB;
    std::vector<CornerDots> out;
    for (int f : facesAround(stars_, v)) out.push_back(cornerDots(P.row(m_.F(f, 0)), P.row(m_.F(f, 1)), P.row(m_.F(f, 2))));
    return out;
  }

  // Every merged face around v is sound on the model v moves on (exact predicates); the other
  // end and the sphere do not change, and were sound before.
  [[nodiscard]] bool sound(int v, bool onB) const {
    const Mesh& model = onB ? b_ : a_;
    const MatX3d& P = onB ? m_.VB : m_.VA;
    for (int f : facesAround(stars_, v))
      if (!mergedSideSound(faceCorners(P, m_.F, f), faceCorners(model.V, model.F, onB ? m_.faceB(f) : m_.faceA(f)))) return false;
    return true;
  }

  MergedMesh m_;
  const Mesh &a_, &b_;
  double scale2_ = 1;
  const VertexStars& stars_;
};

// Whether merged vertex v may move on model B (onB) or A: it is not one of that model's vertices.
bool movable(const MergedMesh& m, int v, bool onB) {
  const SurfacePoint& sp = onB ? m.onB[static_cast<std::size_t>(v)] : m.onA[static_cast<std::size_t>(v)];
  return sp.kind != SurfacePoint::Vertex;
}

// The movable vertices grouped so that no two of a group share a face (greedy colouring in vertex
// order): a group's vertices move independently, in parallel, with a result that does not depend
// on the threads.
std::vector<std::vector<int>> independentGroups(const MergedMesh& m, const VertexStars& stars) {
  const int nv = m.vertexCount();
  std::vector<int> colour(static_cast<std::size_t>(nv), -1);
  std::vector<int> seenBy;  // seenBy[c] == v: colour c is taken by a neighbour of v
  std::vector<std::vector<int>> groups;
  for (int v = 0; v < nv; ++v) {
    if (!movable(m, v, true) && !movable(m, v, false)) continue;
    for (int f : facesAround(stars, v))
      for (int k = 0; k < 3; ++k)
        if (const int c = colour[static_cast<std::size_t>(m.F(f, k))]; c >= 0) seenBy[static_cast<std::size_t>(c)] = v;
    int c = 0;
    while (c < static_cast<int>(groups.size()) && seenBy[static_cast<std::size_t>(c)] == v) ++c;
    if (c == static_cast<int>(groups.size())) {
      groups.emplace_back();
      seenBy.push_back(-1);
    }
    colour[static_cast<std::size_t>(v)] = c;
    groups[static_cast<std::size_t>(c)].push_back(v);
  }
  return groups;
}

// Relaxes one group's vertices on both models, in chunks in parallel; the number of moves, or -1
// on a cancel.
int relaxGroup(Relaxer& relaxer, const MergedMesh& merged, const std::vector<int>& group, int steps, int threads,
               Progress& progress) {
  constexpr int kChunk = 512;
  const int chunks = static_cast<int>((group.size() + kChunk - 1) / kChunk);
  std::vector<int> moves(static_cast<std::size_t>(chunks), 0);
  parallelFor(chunks, threads, [&](int c, int) {
    if (progress.cancelled()) return;
    const std::size_t end = std::min(group.size(), static_cast<std::size_t>(c + 1) * kChunk);
    for (std::size_t i = static_cast<std::size_t>(c) * kChunk; i < end; ++i)
      for (const bool onB : {true, false})
        if (movable(merged, group[i], onB) && relaxer.relax(group[i], onB, steps)) ++moves[static_cast<std::size_t>(c)];
  });
  if (progress.cancelled()) return -1;
  int total = 0;
  for (const int m : moves) total += m;
  return total;
}

} // namespace

OverlayRelaxResult relaxOverlay(const MergedMesh& merged, const Mesh& a, const Mesh& b,
                                const OverlayRelaxOptions& options, Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  OverlayRelaxResult r;
  const VertexStars stars = buildVertexStars(merged.F, merged.vertexCount());
  Relaxer relaxer(merged, a, b, stars);
  const std::vector<std::vector<int>> groups = independentGroups(merged, stars);
  std::size_t total = 0, done = 0;
  for (const auto& g : groups) total += g.size();
  const int threads = options.threads > 0 ? options.threads : parallelThreads();
  for (int sweep = 0; sweep < options.sweeps; ++sweep)
    for (const auto& group : groups) {
      const int moves = relaxGroup(relaxer, merged, group, options.searchSteps, threads, progress);
      if (moves < 0) {
        r.status = Status::Cancelled;
        r.message = "cancelled";
        return r;
      }
      r.stats.moves += moves;
      done += group.size();
      progress.report(static_cast<double>(done) / static_cast<double>(total * static_cast<std::size_t>(options.sweeps)), "relaxing the overlay");
    }
  r.merged = std::move(relaxer.merged());
  carryAttributes(r.merged, a, b);
  r.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

} // namespace spheremorph::core
