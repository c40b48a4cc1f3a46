#include "core/sphere/surface_parameters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace spheremorph::core {

namespace {

// The signed area of the planar triangle (a, b, c), doubled.
double area2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// v's neighbours counter-clockwise, starting at u.
std::vector<int> orderedRing(int v, int u, const MatX3i& F, const std::vector<int>& star) {
  std::vector<std::pair<int, int>> next;
  for (int f : star) {
    int k = 0;
    while (F(f, k) != v) ++k;
    next.emplace_back(F(f, (k + 1) % 3), F(f, (k + 2) % 3));
  }
  std::vector<int> ring{u};
  while (ring.size() < next.size()) {
    const auto it = std::find_if(next.begin(), next.end(), [&](const auto& e) { return e.first == ring.back(); });
    ring.push_back(it->second);
  }
  return ring;
}

// v's star in the plane: v at the origin, each neighbour at its 3-D distance raised to the power
// that scales the angles around v to a full turn, at the scaled angle (z ↦ z^a).
struct FlatStar {
  int v;
  std::vector<int> ring;
  std::vector<Eigen::Vector2d> at;  // per ring vertex

  FlatStar(int centre, std::vector<int> neighbours, const MatX3d& V) : v(centre), ring(std::move(neighbours)) {
    const std::size_t n = ring.size();
    std::vector<double> theta(n);
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d a = V.row(ring[i]) - V.row(v), b = V.row(ring[(i + 1) % n]) - V.row(v);
      theta[i] = std::atan2(a.cross(b).norm(), a.dot(b));
      total += theta[i];
    }
    const double power = total > 0 ? 2 * M_PI / total : 1;
    at.resize(n);
    double phi = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = std::pow((V.row(ring[i]) - V.row(v)).norm(), power);
      at[i] = r * Eigen::Vector2d(std::cos(phi), std::sin(phi));
      phi += power * theta[i];
    }
  }

  // The planar point of vertex w (v or one of the ring).
  [[nodiscard]] Eigen::Vector2d operator()(int w) const {
    if (w == v) return Eigen::Vector2d::Zero();
    return at[std::find(ring.begin(), ring.end(), w) - ring.begin()];
  }
};

} // namespace

SurfaceParameters::SurfaceParameters(Eigen::Index nv, Eigen::Index nf) : face(nv, -1), bary(nv), members_(nf) {}

void SurfaceParameters::collapse(int v, int u, const MatX3i& F, const std::vector<int>& star, const MatX3d& V) {
  const FlatStar flat(v, orderedRing(v, u, F, star), V);
  std::vector<std::pair<int, Eigen::Vector2d>> points{{v, Eigen::Vector2d::Zero()}};
  for (int f : star) {
    for (int m : members_[f]) {
      Eigen::Vector2d x = Eigen::Vector2d::Zero();
      for (int k = 0; k < 3; ++k) x += bary[m][k] * flat(F(f, k));
      points.emplace_back(m, x);
    }
    members_[f].clear();
  }
  // Each point goes to the replacing face where its smallest coordinate is largest, clamped.
  for (const auto& [m, x] : points) {
    double best = -std::numeric_limits<double>::infinity();
    for (int f : star) {
      if (F(f, 0) == u || F(f, 1) == u || F(f, 2) == u) continue;  // vanishes
      Eigen::Vector2d c[3];
      for (int k = 0; k < 3; ++k) c[k] = flat(F(f, k) == v ? u : F(f, k));
      const double whole = area2(c[0], c[1], c[2]);
      if (!(whole > 0)) continue;
      const Eigen::Vector3d l(area2(x, c[1], c[2]) / whole, area2(c[0], x, c[2]) / whole, area2(c[0], c[1], x) / whole);
      if (l.minCoeff() > best) {
        best = l.minCoeff();
        face[m] = f;
        bary[m] = l.cwiseMax(0.0) / l.cwiseMax(0.0).sum();
      }
    }
    if (best == -std::numeric_limits<double>::infinity()) {  // no replacing face has area in the plane
      face[m] = *std::find_if(star.begin(), star.end(), [&](int f) { return F(f, 0) != u && F(f, 1) != u && F(f, 2) != u; });
      bary[m] = Eigen::Vector3d::Constant(1.0 / 3);
    }
    members_[face[m]].push_back(m);
  }
}

} // namespace spheremorph::core
