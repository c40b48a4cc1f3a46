#pragma once
// How far the map A → B that a morph defines is from an isometry (../shared/METRICS.md, "Map
// distortion"; the measure of Schmidt, Pieper and Kobbelt 2023, weighted by A's area here).
#include "core/mesh/mesh.h"

namespace spheremorph::core {

// A-area-weighted figures of max(σ1, 1/σ2) over the faces, σ the singular values of each face's
// affine map from A to B (B scaled to A's total area).
struct MapDistortion {
  double mean = 0;
  double p50 = 0, p95 = 0, p99 = 0;
  double areaOver10 = 0;  // share of A's area with distortion > 10
};

// The distortion of the piecewise-linear map from VA to VB (both #V x 3 on the faces F). Faces of
// zero area on A are left out.
MapDistortion measureMapDistortion(const MatX3d& VA, const MatX3d& VB, const MatX3i& F);

} // namespace spheremorph::core
