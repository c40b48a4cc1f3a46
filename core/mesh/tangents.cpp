#include "core/mesh/tangents.h"

#include <cmath>

namespace spheremorph::core {

namespace {

// Any unit vector perpendicular to n (n must be non-zero).
Eigen::Vector3d perpendicular(const Eigen::Vector3d& n) {
  const Eigen::Vector3d axis = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(axis).cross(n).normalized();
}

// Angle at corner a of triangle (a, b, c).
double cornerAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = b - a, v = c - a;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

} // namespace

MatX4d computeTangents(const MatX3d& V, const MatX3i& F, const MatX3d& N, const MatX2d& UV) {
  const Eigen::Index nv = V.rows();
  if (UV.rows() != nv || nv == 0) return {};
  const MatX3d normals = N.rows() == nv ? N : vertexNormals(V, F);
  MatX3d tan = MatX3d::Zero(nv, 3), bitan = MatX3d::Zero(nv, 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int i[3] = {F(f, 0), F(f, 1), F(f, 2)};
    const Eigen::Vector3d p[3] = {V.row(i[0]), V.row(i[1]), V.row(i[2])};
    const Eigen::Vector2d t[3] = {UV.row(i[0]), UV.row(i[1]), UV.row(i[2])};
    const Eigen::Vector3d e1 = p[1] - p[0], e2 = p[2] - p[0];
    const Eigen::Vector2d d1 = t[1] - t[0], d2 = t[2] - t[0];
    const double det = d1.x() * d2.y() - d2.x() * d1.y();
    if (det == 0.0 || !std::isfinite(det)) continue;  // no UV extent: no direction to give
    // dP/du and dP/dv of the face's affine map from UV to space; their lengths are irrelevant
    // (normalised below), their signs carry the UV orientation, hence 1/det and not 1/|det|.
    const Eigen::Vector3d su = (e1 * d2.y() - e2 * d1.y()) / det;
    const Eigen::Vector3d sv = (e2 * d1.x() - e1 * d2.x()) / det;
    if (!su.allFinite() || !sv.allFinite()) continue;
    const double nu = su.norm(), nvv = sv.norm();
    for (int k = 0; k < 3; ++k) {
      const double w = cornerAngle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
      if (nu > 0) tan.row(i[k]) += w * su.transpose() / nu;
      if (nvv > 0) bitan.row(i[k]) += w * sv.transpose() / nvv;
    }
  }
  MatX4d T(nv, 4);
  for (Eigen::Index v = 0; v < nv; ++v) {
    Eigen::Vector3d n = normals.row(v).transpose();
    if (n.norm() == 0 || !n.allFinite()) n = Eigen::Vector3d::UnitZ();
    n.normalize();
    Eigen::Vector3d t = tan.row(v).transpose();
    t -= n * n.dot(t);  // Gram-Schmidt: the tangent lies in the tangent plane of the normal
    if (t.norm() < 1e-12) t = perpendicular(n);
    t.normalize();
    const Eigen::Vector3d b = bitan.row(v).transpose();
    const double w = n.cross(t).dot(b) < 0 ? -1.0 : 1.0;
    T.row(v) << t.x(), t.y(), t.z(), w;
  }
  return T;
}

Mesh withTangents(Mesh mesh) {
  if (mesh.hasUV()) mesh.T = computeTangents(mesh.V, mesh.F, mesh.N, mesh.UV);
  return mesh;
}

} // namespace spheremorph::core
