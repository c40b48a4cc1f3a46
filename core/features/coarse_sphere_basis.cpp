#include "core/features/coarse_sphere_basis.h"

#include "core/common/status.h"
#include "core/merge/sphere_samples.h"
#include "core/sphere/sphere_geometry.h"
#include "core/sphere/sphere_locator.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace spheremorph::core {

namespace {

// `count` points of the golden-angle spiral, evenly spread over the unit sphere.
std::vector<Eigen::Vector3d> spiral(int count) {
  std::vector<Eigen::Vector3d> out;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < count; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / count, r = std::sqrt(std::max(0.0, 1.0 - z * z));
    out.emplace_back(r * std::cos(golden * k), r * std::sin(golden * k), z);
  }
  return out;
}

// The convex hull's faces (CGAL) over the rows of P, all of which lie on it, in an order that
// depends on P alone: CGAL lists the hull's vertices in an order that varies from call to call.
// Each face starts at its smallest index and the faces are sorted.
MatX3i hullFacesOf(const MatX3d& P) {
  const Mesh hull = makeConvexHull(P);
  std::map<std::array<double, 3>, int> input;
  for (Eigen::Index i = 0; i < P.rows(); ++i) input.emplace(std::array<double, 3>{P(i, 0), P(i, 1), P(i, 2)}, static_cast<int>(i));
  std::vector<int> row(static_cast<std::size_t>(hull.V.rows()));
  for (Eigen::Index i = 0; i < hull.V.rows(); ++i) {
    const auto it = input.find({hull.V(i, 0), hull.V(i, 1), hull.V(i, 2)});
    if (it == input.end()) throw Error(Status::Failed, "coarse sphere basis: a hull vertex is not one of the points");
    row[static_cast<std::size_t>(i)] = it->second;
  }
  std::vector<std::array<int, 3>> faces;
  for (Eigen::Index f = 0; f < hull.F.rows(); ++f) {
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) t[static_cast<std::size_t>(k)] = row[static_cast<std::size_t>(hull.F(f, k))];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    faces.push_back(t);
  }
  std::sort(faces.begin(), faces.end());
  MatX3i F(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) F(static_cast<Eigen::Index>(f), k) = faces[f][static_cast<std::size_t>(k)];
  return F;
}

} // namespace

CoarseSphereBasis makeCoarseSphereBasis(const MatX3d& X, const std::vector<int>& pinned, int count) {
  count = std::max(count, 12);
  // Spacing of `count` even points: each holds 4π / count of the sphere.
  const double spacing = std::sqrt(4.0 * M_PI / count);
  const double nearCos = std::cos(0.5 * spacing);
  std::vector<Eigen::Vector3d> pts;
  for (const Eigen::Vector3d& p : spiral(count)) {
    bool nearPin = false;
    for (int v : pinned) nearPin = nearPin || p.dot(rowOf(X, v)) > nearCos;
    if (!nearPin) pts.push_back(p);
  }
  const auto firstPinned = static_cast<Eigen::Index>(pts.size());
  for (int v : pinned) pts.push_back(rowOf(X, v));
  MatX3d P(static_cast<Eigen::Index>(pts.size()), 3);
  for (Eigen::Index i = 0; i < P.rows(); ++i) P.row(i) = pts[i].transpose();
  const MatX3i F = hullFacesOf(P);
  CoarseSphereBasis b;
  b.points = P;
  b.dof.assign(static_cast<std::size_t>(P.rows()), -1);
  for (Eigen::Index i = 0; i < firstPinned; ++i) b.dof[static_cast<std::size_t>(i)] = b.dofs++;
  const SphereLocator locator(P, F);
  b.corner.resize(static_cast<std::size_t>(X.rows()));
  b.weight.resize(static_cast<std::size_t>(X.rows()));
  int f = 0;
  for (Eigen::Index v = 0; v < X.rows(); ++v) {
    f = locator.locate(rowOf(X, static_cast<int>(v)), f);
    b.corner[static_cast<std::size_t>(v)] = {F(f, 0), F(f, 1), F(f, 2)};
    b.weight[static_cast<std::size_t>(v)] = locator.barycentric(rowOf(X, static_cast<int>(v)), f);
  }
  return b;
}

Eigen::SparseMatrix<double> coarseProlongation(const CoarseSphereBasis& basis, const std::vector<int>& var,
                                               int free, const std::vector<Eigen::Matrix<double, 2, 3>>& tangent) {
  std::vector<Eigen::Matrix<double, 2, 3>> coarseTangent(static_cast<std::size_t>(basis.points.rows()));
  for (Eigen::Index i = 0; i < basis.points.rows(); ++i)
    coarseTangent[static_cast<std::size_t>(i)] = tangentBasis(rowOf(basis.points, static_cast<int>(i)));
  std::vector<Eigen::Triplet<double>> trip;
  for (std::size_t v = 0; v < var.size(); ++v) {
    if (var[v] < 0) continue;
    for (int k = 0; k < 3; ++k) {
      const auto c = static_cast<std::size_t>(basis.corner[v][static_cast<std::size_t>(k)]);
      if (basis.dof[c] < 0) continue;
      const Eigen::Matrix2d block = basis.weight[v](k) * tangent[v] * coarseTangent[c].transpose();
      for (int r = 0; r < 2; ++r)
        for (int q = 0; q < 2; ++q) trip.emplace_back(2 * var[v] + r, 2 * basis.dof[c] + q, block(r, q));
    }
  }
  Eigen::SparseMatrix<double> P(2 * free, 2 * basis.dofs);
  P.setFromTriplets(trip.begin(), trip.end());
  return P;
}

} // namespace spheremorph::core
