#pragma once
// A global step of the tailored barrier method (eq. 2.4–2.6): all vertices move at once, so that
// room for compressed regions (thin faces far below their margins) comes from the whole map
// instead of diffusing through Gauss–Seidel sweeps.
#include "core/mesh/mesh.h"

#include <Eigen/Core>

namespace spheremorph::core {

// One Gauss–Newton step on max Σ P·X + mu Σ_f log(det_f − margin_f) over unit rows X (#V x 3):
// tangent-plane coordinates per vertex, the barrier's curvature Σ ∇det ∇detᵀ/s² (positive, so
// no inertia correction), the sphere's curvature as a diagonal shift; a sparse Cholesky solve and
// a backtracking line search that keeps every det_f above margin_f. Returns the gain of the
// barrier objective (0 when no step was taken; X is then unchanged).
double globalBarrierStep(MatX3d& X, const MatX3i& F, const MatX3d& P, double mu, const Eigen::VectorXd& margin);

} // namespace spheremorph::core
