#pragma once
// How sound an in-between is (../shared/METRICS.md, "In-between quality"): faces turned against
// both ends, collapsed faces, volume and edge stretch, measured on the frame's positions.
#include "core/mesh/mesh.h"

namespace spheremorph::core {

// The in-between figures of one frame at t.
struct FrameQuality {
  double t = 0;
  double flipped = 0;          // share of faces whose ends agree (n_A·n_B > 0) and whose normal at t is against both
  double collapsed = 0;        // share of faces with area_t < 0.1·((1−t)·area_A + t·area_B)
  double volumeRatio = 1;      // V(t) / ((1−t)·V(A) + t·V(B)), signed volumes
  double edgeStretchP99 = 0;   // 99th percentile over edges of |len_t / ((1−t)·len_A + t·len_B) − 1|
};

// True when face f of the frame Vt is flipped as METRICS.md counts it: its two ends agree
// (n_A·n_B > 0) and its normal in Vt points against both.
bool faceFlipped(const MatX3d& VA, const MatX3d& VB, const MatX3d& Vt, const MatX3i& F, Eigen::Index f);

// Measures the frame Vt at t of a morph from VA to VB (all #V x 3 on the faces F, a closed
// oriented manifold as every merged mesh is).
FrameQuality measureFrame(const MatX3d& VA, const MatX3d& VB, const MatX3d& Vt, const MatX3i& F, double t);

// The q-th percentile (q in [0, 1]) of `values`, interpolated linearly between ranks (numpy's
// default); 0 for no values.
double percentile(std::vector<double> values, double q);

} // namespace spheremorph::core
