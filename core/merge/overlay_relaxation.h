#pragma once
// Relaxation of the overlay (issue 13): the merged mesh's vertices moved within their host
// triangles and edges on the other model, so that the merged faces' map from A to B is less
// distorted. The topology, the sphere positions and both surfaces stay as they are.
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/merge/merged_mesh.h"
#include "core/mesh/mesh.h"

#include <string>

namespace spheremorph::core {

// Options of relaxOverlay().
struct OverlayRelaxOptions {
  // Sweeps over the merged vertices, and pattern-search steps per vertex and sweep: more sweeps of
  // fewer steps converge faster (cow -> bull: 8 x 5 mean 1.75 in 0.8 s; 3 x 30 1.81 in 1.9 s).
  int sweeps = 8;
  int searchSteps = 5;
  int threads = 0;       // 0: all cores
};

// What the relaxation did.
struct OverlayRelaxStats {
  int moves = 0;  // vertex positions changed, over all sweeps and both models
  double seconds = 0;
};

// The relaxed merged mesh and what the relaxation did.
struct OverlayRelaxResult {
  Status status = Status::Ok;
  std::string message;
  MergedMesh merged;
  OverlayRelaxStats stats;
};

// Moves every merged vertex that is not a vertex of model X within its host on X (inside a face
// of X: anywhere in it; on an edge of X: along it) to lower the A-area-weighted symmetric
// Dirichlet energy of its merged faces' affine maps A -> B (B scaled to A's area). A's own
// vertices stay on A and B's on B, so frame 0 is still A and the last frame B. A move is kept only
// if every merged face around the vertex stays sound at the end it moves on (mergedSideSound:
// exact predicates).
// Pattern search in the host's barycentric coordinates, Gauss–Seidel over groups of vertices that
// share no face (each group in parallel; the result does not depend on the threads); the
// attributes are carried to the new surface points at the end.
// `b` is B as merged.
OverlayRelaxResult relaxOverlay(const MergedMesh& merged, const Mesh& a, const Mesh& b,
                                const OverlayRelaxOptions& options, Progress& progress);

} // namespace spheremorph::core
