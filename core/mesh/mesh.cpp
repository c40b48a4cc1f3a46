#include "core/mesh/mesh.h"

#include <Eigen/Geometry>

namespace spheremorph::core {

MatX3d vertexNormals(const MatX3d& V, const MatX3i& F) {
  MatX3d N = MatX3d::Zero(V.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);  // length = 2 * area: area weighting
    for (int k = 0; k < 3; ++k) N.row(F(f, k)) += n.transpose();
  }
  for (Eigen::Index v = 0; v < N.rows(); ++v) {
    const double len = N.row(v).norm();
    if (len > 0) N.row(v) /= len;
  }
  return N;
}

Eigen::VectorXd faceAreas(const MatX3d& V, const MatX3i& F) {
  Eigen::VectorXd A(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    A(f) = 0.5 * (b - a).cross(c - a).norm();
  }
  return A;
}

double boundingBoxDiagonal(const MatX3d& V) {
  if (V.rows() == 0) return 0.0;
  return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
}

Mesh transformedMesh(const Mesh& mesh, const Eigen::Matrix4d& T) {
  Mesh out = mesh;
  const Eigen::Matrix3d A = T.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = T.topRightCorner<3, 1>();
  for (Eigen::Index i = 0; i < out.V.rows(); ++i) out.V.row(i) = (A * mesh.V.row(i).transpose() + t).transpose();
  // Normals transform by the inverse transpose; for a similarity that is the rotation up to scale.
  const Eigen::Matrix3d normalMatrix = A.inverse().transpose();
  for (Eigen::Index i = 0; i < out.N.rows(); ++i) {
    const Eigen::Vector3d n = normalMatrix * mesh.N.row(i).transpose();
    out.N.row(i) = n.norm() > 0 ? n.normalized().transpose() : n.transpose();
  }
  for (Eigen::Index i = 0; i < out.T.rows(); ++i) {
    const Eigen::Vector3d d = A * mesh.T.row(i).head<3>().transpose();
    out.T.row(i).head<3>() = d.norm() > 0 ? d.normalized().transpose() : d.transpose();
  }
  return out;
}

double signedVolume(const MatX3d& V, const MatX3i& F) {
  double vol = 0.0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    vol += a.dot(b.cross(c));
  }
  return vol / 6.0;
}

} // namespace spheremorph::core
