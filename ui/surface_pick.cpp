#include "ui/surface_pick.h"

#include <cmath>
#include <limits>

namespace spheremorph::ui {
namespace {

// The render vertex of triangle `triangle` with the largest barycentric weight w.
int nearestCorner(const SurfaceData& s, int triangle, const float w[3]) {
  const int k = w[0] >= w[1] && w[0] >= w[2] ? 0 : (w[1] >= w[2] ? 1 : 2);
  return static_cast<int>(s.indices[3 * static_cast<std::size_t>(triangle) + static_cast<std::size_t>(k)]);
}

// Every triangle tested (Möller–Trumbore): a display question, so floats are fine here.
std::optional<SurfaceHit> pickByTestingAll(const SurfaceData& s, const QMatrix4x4& transform, QVector3D from, QVector3D dir) {
  auto corner = [&](quint32 v) {
    const std::size_t i = 3 * static_cast<std::size_t>(v);
    return transform.map(QVector3D(s.positions[i], s.positions[i + 1], s.positions[i + 2]));
  };
  SurfaceHit best;
  float bestT = std::numeric_limits<float>::infinity();
  for (std::size_t f = 0; f + 2 < s.indices.size(); f += 3) {
    const QVector3D p0 = corner(s.indices[f]), p1 = corner(s.indices[f + 1]), p2 = corner(s.indices[f + 2]);
    const QVector3D e1 = p1 - p0, e2 = p2 - p0, h = QVector3D::crossProduct(dir, e2);
    const float det = QVector3D::dotProduct(e1, h);
    if (std::abs(det) < 1e-12f) continue;
    const QVector3D d = from - p0;
    const float u = QVector3D::dotProduct(d, h) / det;
    if (u < 0.0f || u > 1.0f) continue;
    const QVector3D q = QVector3D::crossProduct(d, e1);
    const float v = QVector3D::dotProduct(dir, q) / det;
    if (v < 0.0f || u + v > 1.0f) continue;
    const float t = QVector3D::dotProduct(e2, q) / det;
    if (t <= 0.0f || t >= bestT) continue;
    bestT = t;
    best.triangle = static_cast<int>(f / 3);
    best.world = from + t * dir;
    const float w[3] = {1.0f - u - v, u, v};
    best.vertex = nearestCorner(s, best.triangle, w);
  }
  if (best.triangle < 0) return std::nullopt;
  return best;
}

} // namespace

std::optional<SurfaceHit> pickSurfaceData(const SurfaceData& s, const QMatrix4x4& transform, const core::RayPicker* picker,
                                          QVector3D from, QVector3D dir) {
  if (!picker) return pickByTestingAll(s, transform, from, dir);
  // The tree holds the untransformed positions: take the ray into the layer's own frame.
  bool invertible = false;
  const QMatrix4x4 inverse = transform.inverted(&invertible);
  if (!invertible) return pickByTestingAll(s, transform, from, dir);
  const QVector3D o = inverse.map(from), d = inverse.map(from + dir) - o;
  const auto hit = picker->firstHit(Eigen::Vector3d(o.x(), o.y(), o.z()), Eigen::Vector3d(d.x(), d.y(), d.z()));
  if (!hit) return std::nullopt;
  SurfaceHit r;
  r.triangle = hit->triangle;
  r.world = transform.map(QVector3D(static_cast<float>(hit->point.x()), static_cast<float>(hit->point.y()),
                                      static_cast<float>(hit->point.z())));
  const float w[3] = {static_cast<float>(hit->barycentric(0)), static_cast<float>(hit->barycentric(1)),
                      static_cast<float>(hit->barycentric(2))};
  r.vertex = nearestCorner(s, r.triangle, w);
  return r;
}

} // namespace spheremorph::ui
