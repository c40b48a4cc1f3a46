#pragma once
// The validity check every merged mesh must pass before it is used.
#include "core/merge/merged_mesh.h"
#include "core/mesh/mesh.h"

#include <array>

#include <string>

namespace spheremorph::core {

// Why faces F over `vertexCount` vertices are not one closed, oriented, manifold surface of Euler
// characteristic 2 without degenerate faces or unused vertices; "" when they are.
std::string mergedMeshProblem(const MatX3i& F, int vertexCount);

// Exact sign (-1, 0, +1) of ((p1 − p0) × (p2 − p0)) · ((q1 − q0) × (q2 − q0)): whether triangle p
// faces the way triangle q does (interval arithmetic, rationals where the interval holds 0).
int normalAgreementSign(const std::array<Eigen::Vector3d, 3>& p, const std::array<Eigen::Vector3d, 3>& q);

// Why the merged mesh `m` of models `a` and `b` (b as merged) is not fold-free at both ends and on
// the sphere; "" when it is. Every face must be non-degenerate at A's and at B's positions, face
// the way the face of A (of B) it lies over faces (faceA, faceB), and be positively oriented on the
// sphere; all three tests are exact.
std::string mergedFoldProblem(const MergedMesh& m, const Mesh& a, const Mesh& b);

} // namespace spheremorph::core
