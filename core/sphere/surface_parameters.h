#pragma once
// Where each removed vertex of a mesh being simplified lies on the current level's surface (Lee et
// al. 1998, MAPS): the parameterisation that carries a coarse map back to every vertex.
#include "core/mesh/mesh.h"

#include <Eigen/Core>

#include <vector>

namespace spheremorph::core {

// A face of the current level and barycentric coordinates in its corner slots for each removed
// vertex. Each collapse flattens the removed vertex's star conformally (its 3-D angles scaled to a
// full turn, radii to the same power) and relocates the vertex and those lying in its faces into
// the faces that replace them.
class SurfaceParameters {
public:
  // nv vertices and nf faces of the full mesh.
  SurfaceParameters(Eigen::Index nv, Eigen::Index nf);

  // Call before the half-edge collapse v -> u rewrites F (#F x 3, full indices): star is v's faces,
  // whose slot of v becomes u except in the two that vanish; V (#V x 3) the model's positions.
  void collapse(int v, int u, const MatX3i& F, const std::vector<int>& star, const MatX3d& V);

  std::vector<int> face;              // #V: the face each removed vertex lies in (-1: not removed)
  std::vector<Eigen::Vector3d> bary;  // #V: its coordinates in that face's corner slots (convex)

private:
  std::vector<std::vector<int>> members_;  // #F: the removed vertices lying in each face
};

} // namespace spheremorph::core
