#include "core/sphere/star_placement.h"

#include "core/sphere/sphere_geometry.h"
#include "core/sphere/vertex_barrier.h"

#include <cmath>
#include <limits>

namespace spheremorph::core {

namespace {

// The fallback placement of a re-inserted vertex, for a star too thin for the step along the
// new faces' normals (cow refined to 1.5M faces: a neighbour 2.7e-8 away and an old face of
// det 7e-13 left no admissible distance on that line). Searches 32 directions around xu and
// distances from half the longest edge down, and keeps the point whose smallest triple product
// over the star (normals n_k) is largest; false when none is above kMinSafeDet.
bool placeInKernel(const Eigen::Vector3d& xu, const std::vector<Eigen::Vector3d>& normals, double maxEdge,
                   MatX3d& X, int v) {
  Eigen::Vector3d t1 = std::abs(xu.x()) < 0.9 ? Eigen::Vector3d::UnitX().cross(xu) : Eigen::Vector3d::UnitY().cross(xu);
  t1.normalize();
  const Eigen::Vector3d t2 = xu.cross(t1);
  double best = kMinSafeDet;
  Eigen::Vector3d bestX = xu;
  for (int j = 0; j < 32; ++j) {
    const double theta = 2 * M_PI * j / 32;
    const Eigen::Vector3d d = std::cos(theta) * t1 + std::sin(theta) * t2;
    double delta = 0.5 * maxEdge;
    for (int i = 0; i < 60; ++i, delta *= 0.5) {
      const Eigen::Vector3d x = (xu + delta * d).normalized();
      double worst = std::numeric_limits<double>::infinity();
      for (const auto& nk : normals) worst = std::min(worst, nk.dot(x));
      if (worst > best) {
        best = worst;
        bestX = x;
      }
    }
  }
  if (!(best > kMinSafeDet)) return false;
  X.row(v) = bestX.transpose();
  return true;
}

} // namespace

bool placeNearKept(int v, int u, const MatX3i& F, const std::vector<std::vector<int>>& vf, MatX3d& X) {
  // The faces containing u are new; the others were u's faces, positive at u, so they stay
  // positive nearby: step from u into the cone where the new ones are positive.
  const Eigen::Vector3d xu = rowOf(X, u);
  Eigen::Vector3d dir = Eigen::Vector3d::Zero();
  double minEdge = 2.0, maxEdge = 0.0;
  for (int f : vf[v]) {
    int k = 0;
    while (F(f, k) != v) ++k;
    const int b = F(f, (k + 1) % 3), c = F(f, (k + 2) % 3);
    for (int w : {b, c})
      if (w != u) {
        minEdge = std::min(minEdge, (rowOf(X, w) - xu).norm());
        maxEdge = std::max(maxEdge, (rowOf(X, w) - xu).norm());
      }
    if (b == u || c == u) {
      Eigen::Vector3d nrm = rowOf(X, b).cross(rowOf(X, c));
      nrm -= nrm.dot(xu) * xu;
      if (nrm.norm() > 0) dir += nrm.normalized();
    }
  }
  std::vector<Eigen::Vector3d> normals;
  starNormals(v, F, vf, X, normals);
  if (dir.norm() > 0) {
    dir.normalize();
    double delta = 0.3 * minEdge;
    for (int tries = 0; tries < 80; ++tries, delta *= 0.5) {
      const Eigen::Vector3d x = (xu + delta * dir).normalized();
      bool inside = true;
      for (const auto& nk : normals)
        if (!(nk.dot(x) > kMinSafeDet)) {
          inside = false;
          break;
        }
      if (inside) {
        X.row(v) = x.transpose();
        return true;
      }
    }
  }
  return placeInKernel(xu, normals, maxEdge, X, v);
}

void starNormals(int v, const MatX3i& F, const std::vector<std::vector<int>>& vf, const MatX3d& X,
                 std::vector<Eigen::Vector3d>& out) {
  out.clear();
  for (int f : vf[v]) {
    int k = 0;
    while (F(f, k) != v) ++k;
    out.push_back(rowOf(X, F(f, (k + 1) % 3)).cross(rowOf(X, F(f, (k + 2) % 3))));
  }
}

void relaxInStar(int v, const Eigen::Vector3d& p, double mu, const MatX3i& F, const std::vector<std::vector<int>>& vf,
                 MatX3d& X) {
  // Called once or more per vertex of a refinement: the buffers are kept between calls.
  thread_local std::vector<Eigen::Vector3d> normals;
  thread_local std::vector<double> margins;
  starNormals(v, F, vf, X, normals);
  margins.assign(normals.size(), kMinSafeDet);
  Eigen::Vector3d x = rowOf(X, v);
  improveVertex(x, p, normals.data(), margins.data(), static_cast<int>(normals.size()), mu, 4);
  X.row(v) = x.transpose();
}

} // namespace spheremorph::core
