#include "core/sphere/initial_maps.h"
#include "core/sphere/sphere_geometry.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace spheremorph::core {

namespace {

// A start whose smallest triple product is below this fraction of the mean one is rejected: the
// optimiser would begin against the wall (thesis-style smoothing leaves 1e-10..1e-14 there).
constexpr double kDegenerateFraction = 1e-6;
// Iterations without fewer folds after which the smoothing counts as stuck.
constexpr int kStagnation = 150;

int countFolded(const MatX3d& X, const MatX3i& F, double& minDet) {
  int folded = 0;
  minDet = std::numeric_limits<double>::infinity();
  for (int f = 0; f < F.rows(); ++f) {
    const double d = tripleProduct(rowOf(X, F(f, 0)), rowOf(X, F(f, 1)), rowOf(X, F(f, 2)));
    minDet = std::min(minDet, d);
    if (!(d > kMinSafeDet)) ++folded;
  }
  return folded;
}

} // namespace

InitialMap laplaceSmoothing(const MatX3i& F, MatX3d X, int maxIterations, Progress& progress) {
  InitialMap m;
  const int nV = static_cast<int>(X.rows());
  const double meanDet = 8.0 * M_PI / std::max<Eigen::Index>(1, F.rows());
  MatX3d Y(nV, 3);
  int folded = 0;
  double minDet = 0;
  int bestFolded = std::numeric_limits<int>::max();
  int bestAt = 0;
  for (int it = 0;; ++it) {
    m.iterations = it;
    folded = countFolded(X, F, minDet);
    if (folded == 0) {
      if (minDet < kDegenerateFraction * meanDet) {
        std::ostringstream os;
        os << "the smoothed map is nearly degenerate (smallest triple product " << minDet << ", "
           << minDet / meanDet << " of the mean)";
        m.message = os.str();
      } else {
        m.ok = true;
      }
      break;
    }
    const double spread = X.colwise().mean().norm();
    if (!std::isfinite(spread) || spread > 0.9) {
      std::ostringstream os;
      os << "the smoothing collapsed towards a point after " << it << " iterations (" << folded
         << " triangles still folded)";
      m.message = os.str();
      break;
    }
    // Folds that stopped decreasing will not unfold (the thesis loop would run forever).
    if (folded < bestFolded) {
      bestFolded = folded;
      bestAt = it;
    } else if (it - bestAt >= kStagnation) {
      std::ostringstream os;
      os << folded << " triangles still folded after " << it << " smoothing iterations (no progress in the last "
         << kStagnation << ")";
      m.message = os.str();
      break;
    }
    if (it >= maxIterations) {
      std::ostringstream os;
      os << folded << " triangles still folded after " << it << " smoothing iterations";
      m.message = os.str();
      break;
    }
    if (progress.cancelled()) {
      m.cancelled = true;
      m.message = "cancelled";
      break;
    }
    if (it % 16 == 0) progress.report(static_cast<double>(it) / maxIterations, "Laplacian smoothing on the sphere");
    // Thesis §2.2.1: V = Σ area_i centroid_i / |Σ area_i centroid_i| over the incident triangles.
    Y.setZero();
    for (int f = 0; f < F.rows(); ++f) {
      const Eigen::Vector3d a = rowOf(X, F(f, 0)), b = rowOf(X, F(f, 1)), c = rowOf(X, F(f, 2));
      const double area = 0.5 * (b - a).cross(c - a).norm();
      const Eigen::RowVector3d w = (area / 3.0) * (a + b + c).transpose();
      for (int k = 0; k < 3; ++k) Y.row(F(f, k)) += w;
    }
    for (int v = 0; v < nV; ++v) {
      const double n = Y.row(v).norm();
      if (n > 1e-300) X.row(v) = Y.row(v) / n;
    }
  }
  m.X = std::move(X);
  return m;
}

InitialMap laplaceInitialMap(const MatX3i& F, const MatX3d& P, int maxIterations, Progress& progress) {
  MatX3d X = P;
  for (int v = 0; v < X.rows(); ++v) {
    const double n = X.row(v).norm();
    if (n > 0) X.row(v) /= n;
    else X.row(v) = Eigen::RowVector3d(0, 0, 1);  // a vertex at the centre: put it anywhere
  }
  return laplaceSmoothing(F, std::move(X), maxIterations, progress);
}

} // namespace spheremorph::core
