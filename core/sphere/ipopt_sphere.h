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

// Brechbühler's formulation (eq. 2.1–2.3): |X_i|² = 1, every spherical face area = 4π/#F, and
// det ≥ faceEps_f per face in place of the six angle bounds (equivalent for spherical triangles);
// maximises Σ over face edges of cos(arc length). Exact gradients and Jacobians; the Hessian is
// Ipopt's limited-memory approximation (the area Hessians are long and this is a comparison).
IpoptSphereResult ipoptBrechbuhlerMap(const MatX3d& X0, const MatX3i& F, const MatX3d& P,
                                      const Eigen::VectorXd& faceEps, int maxIterations, Progress& progress);

} // namespace spheremorph::core
