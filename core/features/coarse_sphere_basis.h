#pragma once
// Coarse tangent displacements of a sphere map (issue 13, coarse-to-fine): hat functions of a coarse
// spherical triangulation, sampled at the points of a fine map, so that a Newton step can move
// whole regions of the fine map smoothly with a few thousand unknowns instead of one per vertex.
#include "core/mesh/mesh.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <array>
#include <vector>

namespace spheremorph::core {

// A coarse triangulation of the sphere and where each fine point lies in it.
struct CoarseSphereBasis {
  MatX3d points;                          // #C x 3 unit rows: the coarse vertices (spiral, then pinned)
  std::vector<int> dof;                   // #C: index of the vertex's 2 tangent unknowns, -1 when pinned
  int dofs = 0;                           // coarse vertices that move
  std::vector<std::array<int, 3>> corner; // per fine point: the coarse triangle that holds it
  std::vector<Eigen::Vector3d> weight;    // per fine point: its gnomonic barycentric coordinates there
};

// About `count` evenly spread coarse vertices (a Fibonacci spiral) plus the fine points `pinned`
// (rows of X), which become coarse vertices that do not move; spiral points nearer to a pinned
// one than half the spacing are left out. The triangulation is their convex hull (CGAL, exact
// predicates), numbered by the points alone so that the basis does not vary between calls;
// every row of X is located in it with SphereLocator.
CoarseSphereBasis makeCoarseSphereBasis(const MatX3d& X, const std::vector<int>& pinned, int count);

// The prolongation of a Newton step: (2·free) x (2·basis.dofs), fine row pair var[v] of vertex v
// (var[v] < 0: not free) gets β_i·T_v·C_iᵀ for each moving corner i, where T_v (tangent[v]) and
// C_i (tangentBasis of the coarse vertex) are 2 x 3 tangent bases: the coarse vertices'
// tangent displacements interpolated linearly, seen in each fine vertex's tangent plane.
Eigen::SparseMatrix<double> coarseProlongation(const CoarseSphereBasis& basis, const std::vector<int>& var,
                                               int free, const std::vector<Eigen::Matrix<double, 2, 3>>& tangent);

} // namespace spheremorph::core
