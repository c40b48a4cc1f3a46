#include "core/sphere/sphere_locator.h"

#include "core/mesh/edge_key.h"
#include "core/merge/sphere_predicates.h"

#include <unordered_map>

namespace spheremorph::core {

SphereLocator::SphereLocator(const MatX3d& sphere, const MatX3i& F) : S_(sphere), F_(F) {
  std::unordered_map<std::uint64_t, int> faceOfEdge;  // directed edge (i, j) -> its face
  faceOfEdge.reserve(3 * F.rows());
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) faceOfEdge[directedEdgeKey(F(f, k), F(f, (k + 1) % 3))] = f;
  across_.resize(F.rows());
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const auto it = faceOfEdge.find(directedEdgeKey(F(f, (k + 1) % 3), F(f, k)));
      across_[f][k] = it == faceOfEdge.end() ? -1 : it->second;
    }
}

int SphereLocator::locate(const Eigen::Vector3d& u, int hint) const {
  const int nf = static_cast<int>(F_.rows());
  int f = hint >= 0 && hint < nf ? hint : 0;
  int came = -1;
  // A visibility walk: leave through an edge that sees u on its outer side. Starting the tests
  // after the edge we came through keeps the walk from stepping straight back.
  for (int step = 0; step < nf; ++step) {
    int exit = -1;
    for (int i = 0; i < 3 && exit < 0; ++i) {
      const int k = (came + 1 + i) % 3;
      if (sphereOrientation(S_.row(F_(f, k)).data(), S_.row(F_(f, (k + 1) % 3)).data(), u.data()) < 0) exit = k;
    }
    if (exit < 0) return f;
    const int next = across_[f][exit];
    if (next < 0) break;
    came = -1;
    for (int k = 0; k < 3; ++k)
      if (across_[next][k] == f) came = k;
    f = next;
  }
  for (int g = 0; g < nf; ++g) {  // a walk that cycles (only on maps that are not fold-free)
    bool inside = true;
    for (int k = 0; k < 3 && inside; ++k)
      inside = sphereOrientation(S_.row(F_(g, k)).data(), S_.row(F_(g, (k + 1) % 3)).data(), u.data()) >= 0;
    if (inside) return g;
  }
  return f;
}

Eigen::Vector3d SphereLocator::barycentric(const Eigen::Vector3d& u, int f) const {
  Eigen::Vector3d l;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d sj = S_.row(F_(f, (i + 1) % 3)), sk = S_.row(F_(f, (i + 2) % 3));
    l(i) = u.dot(sj.cross(sk));
  }
  return l / l.sum();
}

MappedPoint surfacePoint(const SphereLocator& locator, const MatX3d& V, const Eigen::Vector3d& u, int f) {
  // λ_i = n_i·u / (N·u) with n_i = s_j × s_k and N = Σ n_i, so p = M u / (N·u), M = Σ P_i n_iᵀ.
  const MatX3i& F = locator.faces();
  const MatX3d& S = locator.sphere();
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  Eigen::Vector3d N = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d n = Eigen::Vector3d(S.row(F(f, (i + 1) % 3))).cross(Eigen::Vector3d(S.row(F(f, (i + 2) % 3))));
    M += Eigen::Vector3d(V.row(F(f, i))) * n.transpose();
    N += n;
  }
  const double d = N.dot(u);
  MappedPoint sp;
  sp.p = M * u / d;
  sp.dp = (M - sp.p * N.transpose()) / d;
  return sp;
}

} // namespace spheremorph::core
