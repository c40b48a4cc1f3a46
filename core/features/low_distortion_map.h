#pragma once
// The low-distortion inter-surface map (issue 13): B's sphere map optimised so that the map it
// induces between the two surfaces is as isometric as possible, with every enabled pair exact.
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/features/feature_pairs.h"
#include "core/mesh/mesh.h"

#include <string>
#include <vector>

namespace spheremorph::core {

// Options of computeLowDistortionMap().
struct LowDistortionMapOptions {
  int pullIterations = 25;        // Newton steps per pull phase (each a sparse Cholesky solve)
  int relaxIterations = 20;       // free Newton steps of the last phase, the pairs fixed
  double tolerance = 1e-4;        // a phase ends when a step lowers the energy by less than this share
  double barrierWeight = 1e-4;    // weight of −log det of B's spherical triangles (keeps them oriented)
  double sphereWeight = 1e-2;     // weight of the symmetric Dirichlet energy of B's map itself: infinite where a
                                  // spherical triangle degenerates, so Newton steps see the fold coming
  double maxStepRad = 0.1;        // no vertex moves farther than this along the sphere in one step
  std::vector<double> pullWeights = {10, 1e3, 1e5};  // penalty weights that pull the pairs in turn
  // Automatic pairs are let go in A's own relaxation (the first pass), so that the distortion
  // rather than the features places the map around them; the passes that follow pull them again
  // and the last one holds every pair, so they end exact. Manual pairs are always held. Measured
  // on 12 pairs in docs/benchmarks.md ("Automatic pairs let go in the first pass"). On the single
  // level of 2026-12-17, letting them go in the last pass was worse (camel -> bear_bis 4.2 -> 7.1).
  bool releaseAutomaticPairs = true;
  // With releaseAutomaticPairs, the last pass (A's) lets them go too: for the simplified models
  // of the coarse-to-fine map, whose full level then pulls every pair again.
  bool releaseInLastPass = false;
  // Coarse-to-fine relaxation: before its free Newton steps, the relaxation takes up to
  // coarseIterations steps within the hat functions of each of these coarse triangulations of the
  // sphere (about that many vertices each, coarsest first; empty: free steps only). Measured
  // with the automatic pairs in docs/benchmarks.md ("Coarse-to-fine relaxation").
  std::vector<int> coarseLevels = {300, 3000};
  int coarseIterations = 10;
  int passes = 2;                 // alternating passes: B's map against A's, then A's against B's, ...
  // Coarse-to-fine over the models (low_distortion_coarse_to_fine.h), largest level first: the
  // first level that both models exceed twice over is the one the map is solved on (simplified to
  // about that many vertices), itself through the smaller levels, then carried back and relaxed
  // on the full models by their own energies and fineRelaxIterations steps of A's pass (empty:
  // a single level). Measured in docs/benchmarks.md ("The map solved on simplified models" and
  // "Three levels of simplified models").
  std::vector<int> coarseMeshVertices = {4000, 1000, 250};
  int coarseToFineFrom = 2000;    // models with fewer vertices than this take a single level (the
                                  // levels under a coarse model ignore it)
  int fineRelaxIterations = 20;
  // Wall-clock limit (<= 0: none, the default); the last fold-free iterate is kept. The iteration
  // counts above bound the work; a time limit makes the map depend on the machine and its load
  // (the sanitizer build took 48 s for cow -> bull alone, 161 steps, and stopped at a different
  // iterate under the 60 s limit this had when two tests shared the cores).
  double maxSeconds = 0;
  int threads = 0;                // threads of the loops and factorisations (0: every core); the result does not depend on it
};

// A pair the map could not make exact, and why.
struct UnmetPair {
  int index = -1;          // into the pairs
  double angleDeg = 0;     // its final angle on the sphere
  std::string reason;
};

// The optimised map of B and what it achieved.
struct LowDistortionMapResult {
  Status status = Status::Ok;
  std::string message;
  MatX3d sphere;                   // #VB x 3 unit rows, certified fold-free: B's map
  MatX3d sphereA;                  // #VA x 3 A's map (moved by the second pass), certified fold-free
  std::vector<double> pairAngleRad;  // per pair (NaN for a disabled one): angle between map_B(b) and map_A(a)
  std::vector<UnmetPair> unmet;    // enabled pairs not exact (empty when all are)
  int pairsUsed = 0;               // enabled pairs
  double energyStart = 0;          // Σ_f w_f·SD_f over B's faces (w: area shares; 4 = isometric) at the start
                                   // (coarse-to-fine: at the maps carried back from the coarse level)
  double energyEnd = 0;            // ... at the result
  int iterations = 0;              // Newton steps, all phases
  int coarsePulls = 0;             // pull phases that free steps left over a step from a pair, taken up by coarse ones
  double seconds = 0;
  int flipped = 0, degenerate = 0; // exact certificate of both maps (both 0)
  // The coarse level of a coarse-to-fine map (all 0 for a single level).
  struct CoarseMesh {
    int verticesA = 0, verticesB = 0;  // the simplified models' vertices
    int iterations = 0;                // Newton steps there (included in `iterations`)
    int fallbacks = 0;                 // vertices left off where the coarse map put them (a triangle would fold)
    bool fineRelaxed = false;          // whether A's pass on the full models was kept (it lowered the energy both ways)
    int levels = 0;                    // simplified levels under the full models (the coarse one solved through the rest)
  } coarseMesh;
};

// Minimises the symmetric Dirichlet energy of the map from B's surface (scaled to A's area) to
// A's: each B vertex stands for the point of A its sphere position falls on through A's map
// (piecewise linear, SphereLocator), each B face for the triangle of those points. Projected Newton
// (PSD per-face Hessians, Gauss–Newton through A's map) on the tangent planes of B's sphere points,
// with a log barrier on the orientation of B's spherical triangles and a line search that keeps
// them all positive. First the pairs are pulled to their partners by growing penalties, then set
// exactly (map_B(b) = map_A(a), bit for bit) where B's triangles stay oriented, and held fixed while
// the rest relaxes. Ideas from Schmidt, Pieper, Kobbelt 2023 and Schreiner et al. 2004 (landmark
// phase, then distortion); the result is certified with exact predicates.
// VA, FA, sphereA: model A and its certified map; VB, FB: model B (in A's frame);
// startB: #VB x 3 a certified fold-free map of B.
LowDistortionMapResult computeLowDistortionMap(const MatX3d& VA, const MatX3i& FA, const MatX3d& sphereA,
                                               const MatX3d& VB, const MatX3i& FB, const MatX3d& startB,
                                               const FeaturePairs& pairs, const LowDistortionMapOptions& options,
                                               Progress& progress);

// The symmetric Dirichlet energies of the map both ways, B's faces against A plus A's against B
// (each Σ_f w_f·SD_f as in energyStart, 8 for an isometry), without barrier or pull terms.
double interSurfaceEnergy(const MatX3d& VA, const MatX3i& FA, const MatX3d& sphereA, const MatX3d& VB,
                          const MatX3i& FB, const MatX3d& sphereB);

} // namespace spheremorph::core
