#pragma once
// Point location on a spherical triangulation (a fold-free sphere map) and the surface point a
// sphere point stands for: the inverse of the map, piecewise linear over the model's faces.
#include "core/mesh/mesh.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace spheremorph::core {

// Locates unit vectors in the faces of a fold-free sphere map by walking across edges, every step
// decided by the exact orientation predicate (core/merge/sphere_predicates.h).
class SphereLocator {
public:
  // sphere: #V x 3 unit rows, a certified fold-free map of the faces F (#F x 3). Both are copied.
  SphereLocator(const MatX3d& sphere, const MatX3i& F);

  // A face whose spherical triangle contains u (on its boundary included), walking from face
  // `hint` (any valid face; the nearer, the faster); falls back to testing every face.
  [[nodiscard]] int locate(const Eigen::Vector3d& u, int hint) const;

  // Gnomonic barycentric coordinates of u in face f: λ_i ∝ det[u, s_j, s_k] (the point where the
  // ray through u meets the flat triangle), summing to 1; all >= 0 when f contains u.
  [[nodiscard]] Eigen::Vector3d barycentric(const Eigen::Vector3d& u, int f) const;

  // The faces (#F x 3) and sphere (#V x 3) it walks on.
  [[nodiscard]] const MatX3i& faces() const { return F_; }
  [[nodiscard]] const MatX3d& sphere() const { return S_; }

private:
  MatX3d S_;
  MatX3i F_;
  std::vector<std::array<int, 3>> across_;  // #F: the face across edge (k, k+1) of each face
};

// The model's point that sphere point u stands for, through face f of the map, and its Jacobian:
// p(u) = Σ λ_i(u) P_i with gnomonic λ (SphereLocator::barycentric), dp/du (3 x 3, zero along u).
struct MappedPoint {
  Eigen::Vector3d p;
  Eigen::Matrix3d dp;
};
// V: #V x 3 the model's positions; locator: its sphere map.
MappedPoint surfacePoint(const SphereLocator& locator, const MatX3d& V, const Eigen::Vector3d& u, int f);

} // namespace spheremorph::core
