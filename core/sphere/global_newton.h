#pragma once
// The global phase of the tailored barrier method (eq. 2.4–2.6): Newton steps that move all
// vertices at once, so that room for compressed regions (faces far below their margins) comes from
// the whole map instead of diffusing through Gauss–Seidel sweeps.
#include "core/common/progress.h"
#include "core/mesh/mesh.h"

#include <Eigen/Core>

namespace spheremorph::core {

// Settings of barrierNewton().
struct BarrierNewtonSettings {
  double mu = 1e-3;             // barrier weight (absolute, not in units of h)
  int maxSteps = 40;            // Newton steps
  double tolerance = 1e-7;      // converged when every margin holds and the decrement g·d/2 < this × #V
  bool stopAtMargins = false;   // stop as soon as every face holds its margin (a phase one)
  double maxSeconds = 1e30;     // stop after this much time (the map is then still fold-free)
  double maxStep = 0.05;        // longest move of a vertex in one step (radians)
  double maxWeight = 1e6;       // largest barrier weight of a face below its margin (relative)
  double initialDamping = 0.1;  // first Levenberg–Marquardt damping, in units of the mean Hessian diagonal
  int patchRings = -1;          // ≥ 0: only vertices within this many rings of faces below margin move; < 0: all
};

// What barrierNewton() did.
struct BarrierNewtonStats {
  int steps = 0;             // accepted Newton steps
  bool converged = false;    // every margin holds (and, without stopAtMargins, the decrement is small)
  double marginReached = 0;  // min(1, min_f det_f / margin_f) at the end
  int movingVertices = 0;    // vertices that were free to move
  bool cancelled = false;
};

// Maximises Σ P·X + mu Σ_f w_f log(det_f − margin'_f) over unit rows X (#V x 3) of faces F, from a
// fold-free X. Riemannian Newton steps in tangent-plane coordinates (2 per vertex): each face's
// 6 x 6 block of the exact Hessian (the triple product's mixed second derivatives and the sphere's
// curvature) made positive semidefinite by clamping its eigenvalues, a sparse Cholesky solve whose
// pattern is analysed once, adaptive Levenberg–Marquardt damping, and a backtracking line search
// that keeps det_f > margin'_f (and ≥ kMinSafeDet) on every face. A face below its margin starts
// with margin'_f = det_f/2 and a weight w_f that doubles after every step until det_f reaches
// margin_f, where it switches to margin_f and w_f = 1: the push grows only where the objective
// compresses. Measured on man (as phase one after the sweeps at every progressive level and the
// fine level, mu = 0.05 h, at most 30 steps, ε = 0.3·4π/#F, no margin cap): levels up to 8,864
// faces reach every margin in 0–15 steps, larger ones stop at 30 steps; the objective rises from
// 7723 to 8035 and the area ratio p99/p1 falls from 322 to 82, but the face blocks and
// factorisations made the 14-mesh bench about 3 x slower (12 steps: 112 s against 35 s at load 7).
// With patchRings ≥ 0 only the vertices near the faces below their margins move (the rest is
// fixed and only the faces touching the patch enter the system): the fine level's phase one
// (BarrierSettings::newtonPhaseOneSteps, newtonPatchRings) uses 10 steps on a 5-ring patch.
BarrierNewtonStats barrierNewton(MatX3d& X, const MatX3i& F, const MatX3d& P, const Eigen::VectorXd& margin,
                                 const BarrierNewtonSettings& settings, const Progress& progress);

} // namespace spheremorph::core
