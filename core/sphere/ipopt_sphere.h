#pragma once
// The reference solvers: thesis eq. 2.4–2.6 and Brechbühler's eq. 2.1–2.3, solved by Ipopt.
#include "core/common/progress.h"
#include "core/mesh/mesh.h"

#include <Eigen/Core>
#include <string>

namespace spheremorph::core {

// What an Ipopt run did.
struct IpoptSphereResult {
  MatX3d X;              // the final iterate, rows normalised (certify before use)
  int iterations = 0;
  bool converged = false;
  bool cancelled = false;
  std::string message;   // Ipopt's return status in words
  double objective = 0;  // Σ P·X
};

// Maximises Σ P·X subject to |X_i|² = 1 and det[X_a X_b X_c] ≥ faceEps_f per face (eq. 2.4–2.6), from
// the fold-free start X0, with exact sparse gradients, Jacobians and Lagrangian Hessians.
IpoptSphereResult ipoptThesisMap(const MatX3d& X0, const MatX3i& F, const MatX3d& P,
                                 const Eigen::VectorXd& faceEps, int maxIterations, Progress& progress);

// Settings of ipoptBrechbuhlerMap().
struct BrechbuhlerSettings {
  double epsilon = 1e-4;       // orientation margin: det[a b c] >= epsilon (the angle bounds)
  double areaTolerance = 0.2;  // every face area within (1 ± this)·4π/#F (eq. 2.2 as a band)
  int maxIterations = 500;     // Ipopt iterations over all band stages
  int maxStages = 30;          // band continuation stages before the final band
  double bandShrink = 1.25;    // each stage's band is this much narrower than its start's areas
  double stageObjectiveWeight = 1e-3;  // objective weight in the stages before the final band
  double tolerance = 1e-6;     // Ipopt's scaled optimality tolerance
  int printLevel = 0;          // Ipopt's print_level (0: silent)
  bool derivativeTest = false; // run Ipopt's second-order derivative checker first
};

// Brechbühler's formulation (eq. 2.1–2.3): |X_i|² = 1; every spherical face area within
// (1 ± areaTolerance)·4π/#F (Brechbühler's equal areas, relaxed to a band: exact equality leaves
// no freedom for the objective and no interior for Ipopt); det >= epsilon per face in place of
// the six angle bounds (equivalent for spherical triangles); maximises Σ over face edges of
// cos(arc length). Exact sparse gradients, Jacobians and Lagrangian Hessians, constraints scaled
// to O(1). The result's objective is that sum of cosines.
IpoptSphereResult ipoptBrechbuhlerMap(const MatX3d& X0, const MatX3i& F, const BrechbuhlerSettings& settings,
                                      Progress& progress);

} // namespace spheremorph::core
