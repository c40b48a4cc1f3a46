#pragma once
// The tailored solver of the feature-constrained map (thesis §3.2.4): a primal log-barrier
// Newton method on the product of unit spheres, in place of Ipopt.
#include "core/common/progress.h"
#include "core/mesh/mesh.h"

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace spheremorph::core {

// The constrained problem both solvers of computeFeatureMap() see: minimise Σ_p (1 − t_p·x_{v_p})
// over unit vectors x subject to lo_e < x_i·x_j < hi_e for every edge e = (i, j) (the ε band of
// eq. 3.3) and detScale_f · det[x_a x_b x_c] > detLo for every face f (orientation).
struct FeatureMapProblem {
  const MatX3i* F = nullptr;                                // #F x 3 faces of B
  const std::vector<std::pair<int, int>>* edges = nullptr;  // #E undirected edges
  std::vector<double> edgeLo, edgeHi;                       // #E bounds on x_i·x_j (lo <= -1 / hi >= 1: none)
  std::vector<double> detScale;                             // #F: 1 / the face's det in B's own map
  double detLo = 0.25;                                      // required share of the initial det
  std::vector<std::pair<int, Eigen::Vector3d>> targets;     // (vertex of B, unit target on A's sphere)
};

// Settings of solveFeatureMapBarrier().
struct FeatureBarrierSettings {
  double muStart = 1e-2;     // first barrier weight
  double muEnd = 1e-9;       // the path is followed down to this weight
  double muFactor = 0.3;     // barrier reduction per stage (measured on cow -> bull: 0.1 and superlinear
                             // cuts leave the iterate too far from the next centre, and cost more steps)
  double dualSafeguard = 1e4;  // multipliers stay within this factor of mu / slack
  int maxNewton = 400;       // Newton steps over all stages
  int newtonPerStage = 30;   // at most this many Newton steps per barrier weight
  double centring = 0.2;     // a stage ends when the Newton decrement² / mu falls below this
  double stallTolerance = 0.01; // the path ends early, counted as converged, once a stage on its tail lowered the
                             // objective by less than this share of it (0: always follow it down to muEnd).
                             // Measured: cow -> bull 266 -> 194 steps (+0.24% objective), camel -> bear_bis
                             // 299 -> 269 (+0.04%); hand with six pulls ends 8.7e-6 above Ipopt's optimum
                             // (0.02 would stop it a stage earlier, 2.8e-5 above)
  int threads = 0;           // threads of each factorisation (0: every core); the result does not depend on it
  double maxSeconds = 60;    // CPU-time limit of the calling thread (<= 0: none; the factorisation's helper threads are
                             // not counted); the last (feasible) iterate is kept
};

// What solveFeatureMapBarrier() did.
struct FeatureBarrierResult {
  MatX3d X;                  // #V x 3 unit rows, strictly feasible (in double arithmetic)
  int newtonSteps = 0;
  int stages = 0;
  int factorizations = 0;    // sparse Cholesky factorisations, the failed (not positive definite) ones included
  double objective = 0;      // Σ_p (1 − t_p·x_{v_p}) at X
  double finalMu = 0;
  bool converged = false;    // reached muEnd with a centred iterate, or stopped by stallTolerance
  bool stalled = false;      // ended by stallTolerance before muEnd
  bool cancelled = false;
  bool timedOut = false;
  bool feasibleStart = true; // false: the start violated a constraint (nothing was done)
};

// Follows the central path of min Σ(1 − t·x) − mu Σ log(constraint slacks) from mu = muStart
// down to muEnd, primal–dual: one multiplier per slack enters the Hessian (as in Ipopt) and is
// updated by the Newton step of lam·slack = mu. Each Newton step works in the tangent planes of the
// current points (2 unknowns per vertex, exact Riemannian Hessian of the Lagrangian, shifted when
// not positive definite), is solved by a sparse
// Cholesky factorisation whose ordering is computed once, and is retracted by normalisation; the
// backtracking line search accepts only strictly feasible points with sufficient decrease, so every
// iterate keeps every constraint. Polls `progress` at every step and line-search trial.
// start: #V x 3 unit rows, strictly feasible.
FeatureBarrierResult solveFeatureMapBarrier(const FeatureMapProblem& problem, const MatX3d& start,
                                            const FeatureBarrierSettings& settings, Progress& progress);

// The objective Σ_p (1 − t_p·x_{v_p}) of the problem at X (#V x 3).
double featureMapObjective(const FeatureMapProblem& problem, const MatX3d& X);

} // namespace spheremorph::core
