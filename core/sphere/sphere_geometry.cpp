#include "core/sphere/sphere_geometry.h"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>

namespace spheremorph::core {

VertexStars buildVertexStars(const MatX3i& F, int nV) {
  VertexStars s;
  s.start.assign(nV + 1, 0);
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) ++s.start[F(f, k) + 1];
  for (int v = 0; v < nV; ++v) s.start[v + 1] += s.start[v];
  const std::size_t n = static_cast<std::size_t>(F.rows()) * 3;
  s.b.resize(n);
  s.c.resize(n);
  s.face.resize(n);
  std::vector<int> fill(s.start.begin(), s.start.end() - 1);
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);
      const int at = fill[v]++;
      s.b[at] = F(f, (k + 1) % 3);
      s.c[at] = F(f, (k + 2) % 3);
      s.face[at] = f;
    }
  return s;
}

MatX3d normalisedTargets(const MatX3d& V, const MatX3i& F, Eigen::Vector3d* centreOut) {
  // Centre of mass of the enclosed solid: Σ over faces of the tetrahedron (0,a,b,c) centroids
  // weighted by their signed volumes.
  Eigen::Vector3d num = Eigen::Vector3d::Zero();
  double vol = 0.0;
  Eigen::Vector3d areaNum = Eigen::Vector3d::Zero();
  double area = 0.0;
  const Eigen::Vector3d ref = V.rows() ? Eigen::Vector3d(V.colwise().mean().transpose()) : Eigen::Vector3d::Zero();
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = rowOf(V, F(f, 0)) - ref, b = rowOf(V, F(f, 1)) - ref, c = rowOf(V, F(f, 2)) - ref;
    const double v6 = a.dot(b.cross(c));
    vol += v6;
    num += v6 * (a + b + c) / 4.0;
    const double ar = 0.5 * (b - a).cross(c - a).norm();
    area += ar;
    areaNum += ar * (a + b + c) / 3.0;
  }
  Eigen::Vector3d centre = ref;
  if (vol > 1e-12 * std::pow(boundingBoxDiagonal(V), 3)) centre += num / vol;
  else if (area > 0) centre += areaNum / area;
  if (centreOut) *centreOut = centre;
  MatX3d P = V.rowwise() - centre.transpose();
  const double r = P.rows() ? P.rowwise().norm().maxCoeff() : 0.0;
  if (r > 0) P /= r;
  return P;
}

double sphereObjective(const MatX3d& sphere, const MatX3d& P) {
  return (sphere.array() * P.array()).sum();
}

std::vector<std::vector<int>> colourVertices(const VertexStars& stars, int nV) {
  std::vector<int> colour(nV, -1);
  std::vector<std::vector<int>> groups;
  std::vector<char> used;
  for (int v = 0; v < nV; ++v) {
    if (stars.start[v] == stars.start[v + 1]) continue;  // not part of these faces
    used.assign(groups.size() + 1, 0);
    for (int k = stars.start[v]; k < stars.start[v + 1]; ++k) {
      for (int w : {stars.b[k], stars.c[k]})
        if (colour[w] >= 0) used[colour[w]] = 1;
    }
    int c = 0;
    while (used[c]) ++c;
    colour[v] = c;
    if (c == static_cast<int>(groups.size())) groups.emplace_back();
    groups[c].push_back(v);
  }
  return groups;
}

void areaRatioPercentiles(const MatX3d& sphere, const MatX3d& V, const MatX3i& F, double& p01, double& p99) {
  const int nf = static_cast<int>(F.rows());
  p01 = p99 = 0;
  if (nf == 0) return;
  Eigen::VectorXd model = faceAreas(V, F);
  const double modelTotal = model.sum();
  std::vector<double> ratio(nf);
  double sphereTotal = 0;
  Eigen::VectorXd sph(nf);
  for (int f = 0; f < nf; ++f) {
    sph[f] = sphericalTriangleArea(rowOf(sphere, F(f, 0)), rowOf(sphere, F(f, 1)), rowOf(sphere, F(f, 2)));
    sphereTotal += sph[f];
  }
  for (int f = 0; f < nf; ++f) {
    const double ms = model[f] / modelTotal;
    ratio[f] = ms > 0 ? (sph[f] / sphereTotal) / ms : std::numeric_limits<double>::infinity();
  }
  auto pick = [&](double q) {
    const std::size_t i = std::min<std::size_t>(nf - 1, static_cast<std::size_t>(std::llround(q * static_cast<double>(nf - 1))));
    std::nth_element(ratio.begin(), ratio.begin() + i, ratio.end());
    return ratio[i];
  };
  p01 = pick(0.01);
  p99 = pick(0.99);
}

void alignToTargets(MatX3d& X, const MatX3d& P) {
  const Eigen::Matrix3d H = X.transpose() * P;  // Σ x_i p_iᵀ
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1;
  const Eigen::Matrix3d R = svd.matrixV() * D * svd.matrixU().transpose();  // maximises tr(R H)
  X = (X * R.transpose()).eval();
  normaliseRows(X);
}

void normaliseRows(MatX3d& X) {
  for (int i = 0; i < X.rows(); ++i) {
    const double n = X.row(i).norm();
    if (n > 0) X.row(i) /= n;
  }
}

} // namespace spheremorph::core
