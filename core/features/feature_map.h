#pragma once
// Feature-constrained sphere map of model B (thesis §3.2.4, equations 3.2–3.4).
#include "core/common/log.h"
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/features/feature_map_barrier.h"
#include "core/features/feature_pairs.h"
#include "core/mesh/mesh.h"

#include <string>
#include <vector>

namespace spheremorph::core {

// Which optimiser computeFeatureMap() uses for the same constrained problem.
enum class FeatureMapSolver {
  Barrier,  // the tailored log-barrier Newton method (feature_map_barrier.h): the default
  Ipopt,    // Ipopt 3.11 with exact sparse derivatives (the reference)
};

// Options of computeFeatureMap().
struct FeatureMapOptions {
  FeatureMapSolver solver = FeatureMapSolver::Barrier;
  FeatureBarrierSettings barrier;  // settings of the Barrier solver (its maxSeconds is replaced by maxSeconds below)
  double epsilonDeg = 0.5;      // every edge's arc stays within this many degrees of its length in B's own map
  double minDetFraction = 0.25; // orientation constraints: det[a b c] >= this share of the face's initial det
  int maxIterations = 100;      // Ipopt iterations (Ipopt solver only) (the last feasible iterate is used when reached)
  double tolerance = 1e-7;      // Ipopt's convergence tolerance (Ipopt solver only)
  double maxSeconds = 60;       // CPU-time limit of the solve (<= 0: none); the last iterate is then used
  bool verbose = false;         // let Ipopt print its iteration log (debugging)
  double reachDeg = 0.5;        // manual pairs ending farther apart than this are reported as not reached
  bool preRotate = true;        // first rotate B's map rigidly onto the pairs (free: rotations keep every constraint)
  bool derivativeTest = false;  // let Ipopt check the exact derivatives (tests; slow)
  LogSink log;
};

// The optimised map of B and how close the pairs came.
struct FeatureMapResult {
  Status status = Status::Ok;
  std::string message;
  MatX3d sphere;                 // #VB x 3 unit vectors: the feature-constrained map of B
  int pairsUsed = 0;             // enabled pairs with valid vertices
  double meanBeforeDeg = 0, maxBeforeDeg = 0;  // angular distance of the pairs on the input maps
  double meanStartDeg = 0, maxStartDeg = 0;    // ... after the free rigid rotation (preRotate), where the optimisation starts
  double meanAfterDeg = 0, maxAfterDeg = 0;    // ... and on the optimised map
  std::vector<double> afterDeg;  // per pair (index into pairs.pairs; NaN for unused pairs)
  std::vector<int> unreachable;  // manual pairs (indices into pairs.pairs) ending farther than reachDeg
  FeatureMapSolver solver = FeatureMapSolver::Barrier;  // which optimiser produced the map
  int iterations = 0;            // Ipopt iterations or barrier Newton steps
  bool converged = false;        // Ipopt reported success / the barrier path reached its last weight
  double objective = 0;          // eq. 3.4 as minimised: Σ_pairs (1 − a·b) on the result
  double maxEdgeChangeDeg = 0;   // largest change of an edge's arc, degrees
  int flipped = 0, degenerate = 0;  // exact certificate of the result (both must be 0)
  double minDet = 0;
  double seconds = 0;
  bool derivativeTestPassed = true;  // with derivativeTest: Ipopt found no derivative error
};

// Optimises B's sphere map so each enabled pair's B vertex moves towards its partner's point on
// A's sphere (maximising eq. 3.4, sum of a·b) under |v| = 1 (eq. 3.2), every edge's arc within ε
// of its value in B's own map (eq. 3.3 with the thesis' tolerance), and det[a b c] > 0 for every
// face; solved by the tailored barrier method (default) or by Ipopt with exact sparse derivatives,
// warm-started from `sphereB`; the result is certified with CGAL's exact orientation predicate.
// FB: B's faces; sphereB: #VB x 3 B's own map; sphereA: #VA x 3 A's map.
FeatureMapResult computeFeatureMap(const MatX3i& FB, const MatX3d& sphereB, const MatX3d& sphereA,
                                   const FeaturePairs& pairs, const FeatureMapOptions& options, Progress& progress);

// The solver's name on the command line and in reports ("barrier", "ipopt").
const char* featureMapSolverName(FeatureMapSolver solver);
// Parses such a name; returns false for an unknown one.
bool parseFeatureMapSolver(const std::string& name, FeatureMapSolver& out);

// Angle in degrees between two (unit) vectors, robust near 0 and 180.
double angleDeg(const Eigen::Vector3d& u, const Eigen::Vector3d& v);

} // namespace spheremorph::core
