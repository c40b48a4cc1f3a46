#pragma once
// The tailored optimiser of the thesis objective (eq. 2.4–2.6): a log-barrier method on the
// product of spheres, solved by Gauss–Seidel sweeps of exact 2-D Newton steps per vertex with a
// line search that never leaves the feasible set.
#include "core/common/progress.h"
#include "core/mesh/mesh.h"
#include "core/sphere/sphere_geometry.h"

#include <Eigen/Core>

namespace spheremorph::core {

// Maximises p·x + mu Σ_k w_k log(n_k·x − eps_k) (w_k = 1 when w is null) over unit vectors x,
// starting from a strictly feasible x (n_k·x > eps_k for all k), with at most maxNewton Riemannian
// Newton steps (each with a backtracking, feasibility-keeping line search). With the neighbours
// fixed, n_k = X_b × X_c, so n_k·x is the face's triple product: this is one vertex's block of the
// barrier problem.
// Returns the increase of the local objective (0 when x did not move).
double improveVertex(Eigen::Vector3d& x, const Eigen::Vector3d& p, const Eigen::Vector3d* n, const double* eps,
                     int count, double mu, int maxNewton, const double* w = nullptr);

// Settings of the fine-level barrier optimisation.
struct BarrierSettings {
  double muStart = 0.05;     // first barrier weight, in units of the mean edge length h
  double muEnd = 0.001;      // last barrier weight, in units of h
  double muFactor = 0.25;    // barrier reduction per stage
  int maxSweeps = 400;       // Gauss–Seidel sweeps over all vertices after phase one
  int sweepsPerStage = 20;   // at most this many sweeps per barrier weight
  // Phase one: sweeps that bring every face up to its margin, at most phaseOneSweeps. After
  // phaseOneMinSweeps it also ends once at most phaseOneBelowFraction of the faces are below their
  // margins: those few are lifted by the Newton steps and by belowWeightGrowth. Measured from the
  // start of uniform level margins: after 30 sweeps camel and man had 6.7 % of their faces below
  // (man then needed the 100 sweeps: p99/p1 89 against 114), the other 12 CGAL meshes and bunny00
  // refined to 300k faces at most 1.9 % (the sweeps after the 30th changed no percentile there).
  // From the multi-resolution start's area margins all 14 end phase one after 30 sweeps; man
  // refined to 560k faces still needs the 100.
  int phaseOneSweeps = 100;
  int phaseOneMinSweeps = 30;
  double phaseOneBelowFraction = 0.03;
  // Through the continuation, the barrier weight of a face below its margin grows by this factor
  // per sweep (up to belowWeightMax), so that the objective cannot hold it compressed: without it
  // man kept 842 faces below their margins (p99/p1 234), with 1.1 it kept 57 (p99/p1 93).
  double belowWeightGrowth = 1.1;
  double belowWeightMax = 1e4;
  double tolerance = 2e-6;   // a stage ends when a sweep gains less than this × #V
  int threads = 2;           // worker threads for colour-parallel sweeps
  // Phase one: at most this many Newton steps (barrierNewton, at weight muStart) when the sweeps
  // leave faces below their margins; 0: off. On man (1,454 of 34,986 faces below margin after the
  // 100 sweeps) 10 steps on the 5-ring patch (7,660 vertices, 0.4–0.6 s) take the area ratio
  // p99/p1 from 289 to 89; the whole map moving instead costs 1.4 s for 90.
  int newtonPhaseOneSteps = 10;
  // Vertices that phase one's Newton steps move: those within this many rings of the faces below
  // their margins (< 0: all). On man 2 rings left p99/p1 at 160; 3, 4, 5 and 8 rings gave 89–91.
  int newtonPatchRings = 5;
};

// What optimizeBarrier() did.
struct BarrierStats {
  int sweeps = 0;            // Gauss–Seidel sweeps over all vertices
  int stages = 0;            // barrier weights used
  int newtonSteps = 0;       // global Newton steps of phase one
  double marginReached = 0;  // min(1, min_f det_f / margin_f) at the end: 1 when every margin holds
  double objective = 0;      // Σ P·X at the end
  bool cancelled = false;
};

// Per-face margins of eq. 2.5: ε for every face (the thesis), or, with byArea, ε·#F·(face area /
// model area), which bounds every face's area ratio below by about ε·#F/(8π) where it holds.
Eigen::VectorXd faceMargins(const MatX3d& V, const MatX3i& F, double eps, bool byArea);

// Improves a fold-free map X (#V x 3 unit rows) of faces F towards max Σ P·X subject to
// det[X_a X_b X_c] ≥ faceEps_f; every iterate stays fold-free.
BarrierStats optimizeBarrier(MatX3d& X, const MatX3i& F, const MatX3d& P, const Eigen::VectorXd& faceEps,
                             const BarrierSettings& settings, Progress& progress);

// One Gauss–Seidel sweep (colour-parallel) over the vertices grouped by colour, with barrier mu
// and margins scale·faceEps, each face's barrier weighted by weights (all 1 when null); returns
// the total gain of the local objectives.
double barrierSweep(MatX3d& X, const VertexStars& stars, const std::vector<std::vector<int>>& colours,
                    const MatX3d& P, double mu, const Eigen::VectorXd& faceEps, double scale, int threads,
                    const Progress& progress, const Eigen::VectorXd* weights = nullptr);

} // namespace spheremorph::core
