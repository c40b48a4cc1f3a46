#pragma once
// The thesis's initial spherical maps (§2.2.1): area-weighted Laplacian smoothing on the sphere and
// Brechbühler's thermal (latitude/longitude) map. Neither is robust, so both report their failures.
#include "core/common/progress.h"
#include "core/mesh/mesh.h"

#include <string>

namespace spheremorph::core {

// An initial map and whether it can be used as a start.
struct InitialMap {
  bool ok = false;
  std::string message;  // why it cannot be used (collapse, folds that do not unfold, degenerate)
  MatX3d X;             // #V x 3 unit vectors
  int iterations = 0;   // smoothing iterations used
  bool cancelled = false;
};

// Thesis §2.2.1: project the targets P onto the sphere, then move every vertex to the normalised
// area-weighted sum of its incident triangles' centroids until no triangle is folded. Fails on
// collapse towards a point, on folds left after maxIterations, and on nearly degenerate results.
InitialMap laplaceInitialMap(const MatX3i& F, const MatX3d& P, int maxIterations, Progress& progress);

// Continues the thesis's smoothing from a given map X (used to unfold the thermal map).
InitialMap laplaceSmoothing(const MatX3i& F, MatX3d X, int maxIterations, Progress& progress);

// Thesis §2.2.1 after Brechbühler: poles at the two vertices farthest apart, latitude from the
// Laplace system of Algorithm 1, longitude from the system of Algorithm 2 with its steepest-ascent
// cut path, both solved by sparse Cholesky. V are the model positions. Fails when the result has
// folds that Laplacian smoothing does not remove within maxIterations.
InitialMap thermalInitialMap(const MatX3i& F, const MatX3d& V, int maxIterations, Progress& progress);

} // namespace spheremorph::core
