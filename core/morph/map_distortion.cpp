#include "core/morph/map_distortion.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace spheremorph::core {

namespace {

// The 2 x 2 matrix whose columns are the edges p1 − p0 and p2 − p0 in an orthonormal frame of the
// triangle's own plane with e1 along p1 − p0.
Eigen::Matrix2d edgeFrame(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  const Eigen::Vector3d u = p1 - p0, v = p2 - p0;
  const double lu = u.norm();
  const Eigen::Vector3d e1 = u / lu;
  const Eigen::Vector3d e2 = (v - v.dot(e1) * e1).normalized();
  Eigen::Matrix2d M;
  M << lu, v.dot(e1), 0.0, v.dot(e2);
  return M;
}

// The A-area-weighted q-quantile of (value, weight) pairs sorted by value.
double weightedQuantile(const std::vector<std::pair<double, double>>& sorted, double total, double q) {
  double sum = 0;
  for (const auto& [value, weight] : sorted) {
    sum += weight;
    if (sum >= q * total) return value;
  }
  return sorted.empty() ? 0.0 : sorted.back().first;
}

} // namespace

MapDistortion measureMapDistortion(const MatX3d& VA, const MatX3d& VB, const MatX3i& F) {
  MapDistortion d;
  const Eigen::VectorXd areaA = faceAreas(VA, F), areaB = faceAreas(VB, F);
  const double totalA = areaA.sum(), totalB = areaB.sum();
  if (!(totalA > 0 && totalB > 0)) return d;
  const double scale = std::sqrt(totalA / totalB);
  std::vector<std::pair<double, double>> values;  // (distortion, area on A)
  values.reserve(static_cast<std::size_t>(F.rows()));
  double weightSum = 0, weighted = 0, over10 = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    if (!(areaA(f) > 0)) continue;
    const Eigen::Matrix2d MA = edgeFrame(VA.row(F(f, 0)), VA.row(F(f, 1)), VA.row(F(f, 2)));
    const Eigen::Matrix2d MB = scale * edgeFrame(VB.row(F(f, 0)), VB.row(F(f, 1)), VB.row(F(f, 2)));
    const Eigen::Vector2d s = Eigen::JacobiSVD<Eigen::Matrix2d>(MB * MA.inverse()).singularValues();
    const double value = std::max(s(0), 1.0 / s(1));
    values.emplace_back(value, areaA(f));
    weightSum += areaA(f);
    weighted += areaA(f) * value;
    if (value > 10) over10 += areaA(f);
  }
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  d.mean = weighted / weightSum;
  d.p50 = weightedQuantile(values, weightSum, 0.50);
  d.p95 = weightedQuantile(values, weightSum, 0.95);
  d.p99 = weightedQuantile(values, weightSum, 0.99);
  d.areaOver10 = over10 / weightSum;
  return d;
}

} // namespace spheremorph::core
