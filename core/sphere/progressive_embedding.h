#pragma once
// The multi-resolution spherical map (issue 17), fold-free by construction: simplify the mesh by
// half-edge collapses to a tetrahedron, map that to a regular tetrahedron on the sphere, then
// re-insert the vertices in reverse order, each inside the kernel of its star, with barrier
// sweeps at every level (1.8 times the vertices of the last) whose margins give each coarse face
// the model area it stands for (coarse-to-fine, in the spirit of Praun & Hoppe 2003 and Shapiro &
// Tal 1998). The simplification is our own rather than CGAL's Surface_mesh_simplification: it
// records each collapse's face slots so that the refinement undoes it in place, and takes 1 s of
// the 11 s that bunny00 refined to 300k faces needs in all.
// The default start of computeSphereMap(); the fine level's optimisation then starts from it.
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
