#pragma once
// How far one triangulated surface strays from another: closest-point distances from vertices and
// face samples, both ways (the two-sided bound the compact merged mesh keeps, issue 17).
#include "core/mesh/mesh.h"

namespace spheremorph::core {

// Distances from the samples of one surface to another, divided by a reference length.
struct OneSidedDistance {
  double max = 0;   // largest distance of any sample
  double mean = 0;  // mean over the samples
};

// Both directions between a surface S and a model M.
struct TwoSidedDistance {
  OneSidedDistance toModel;    // samples of S to M
  OneSidedDistance fromModel;  // samples of M to S
  // The larger of the two maxima (the Hausdorff distance as far as the samples see it).
  [[nodiscard]] double max() const { return toModel.max > fromModel.max ? toModel.max : fromModel.max; }
};

// Distance from every vertex of (V, F) and four points of every face (the centroid and the three
// points (2/3, 1/6, 1/6) around it) to the nearest point of the surface (W, G), divided by `scale`.
// V, W: #V x 3 / #W x 3 positions; F, G: faces. Runs on up to `threads` threads.
OneSidedDistance surfaceDistance(const MatX3d& V, const MatX3i& F, const MatX3d& W, const MatX3i& G,
                                 double scale, int threads = 2);

// Both directions between (V, F) and the model (W, G), divided by `scale`.
TwoSidedDistance twoSidedDistance(const MatX3d& V, const MatX3i& F, const MatX3d& W, const MatX3i& G,
                                  double scale, int threads = 2);

} // namespace spheremorph::core
