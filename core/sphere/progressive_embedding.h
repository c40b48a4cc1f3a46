#pragma once
// A spherical map that is fold-free by construction: simplify the mesh by half-edge collapses to a
// tetrahedron, map that to a regular tetrahedron on the sphere, then re-insert the vertices in
// reverse order, each inside the kernel of its star, with barrier-smoothing sweeps between levels
// (coarse-to-fine, in the spirit of Praun & Hoppe 2003 and Shapiro & Tal 1998).
#include "core/common/progress.h"
#include "core/mesh/mesh.h"

#include <string>

namespace spheremorph::core {

// What progressiveEmbedding() produced.
struct ProgressiveEmbedding {
  bool ok = false;
  std::string message;   // why it failed (never expected on a closed genus-0 manifold)
  MatX3d X;              // #V x 3 unit vectors, every face positively oriented
  int levels = 0;        // smoothing levels run during refinement
  long long vertexUpdates = 0;  // local Newton solves during the level sweeps
  bool cancelled = false;
};

// Builds the map for faces F (#F x 3) of a closed genus-0 manifold with nV vertices. P (#V x 3)
// are the objective's targets (thesis eq. 2.6) that pull each vertex while it is smoothed; eps is
// the fine-level margin (its coarse-level equivalents scale with the face count).
ProgressiveEmbedding progressiveEmbedding(const MatX3i& F, int nV, const MatX3d& P, double eps,
                                          Progress& progress);

} // namespace spheremorph::core
