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

// A triangle's three corners.
using Corners = std::array<Eigen::Vector3d, 3>;

// The corners of face f of (V, F).
Corners faceCorners(const MatX3d& V, const MatX3i& F, Eigen::Index f);

// True when a merged face is fold-free: its corners pa on A and pb on B are not collinear, it faces
// the way the face qa of A (qb of B) it lies over faces, and its sphere corners s are positively
// oriented. Every test is exact (the normal agreement by interval arithmetic, rationals where the
// interval holds 0).
bool mergedFaceSound(const Corners& pa, const Corners& pb, const Corners& s, const Corners& qa, const Corners& qb);

// mergedFaceSound's test at one end: the merged face's corners p on a model are not collinear and
// it faces the way the model's face q it lies over faces (exact).
bool mergedSideSound(const Corners& p, const Corners& q);

// Why the merged mesh `m` of models `a` and `b` (b as merged) is not fold-free at both ends and on
// the sphere; "" when it is. Every face must be non-degenerate at A's and at B's positions, face
// the way the face of A (of B) it lies over faces (faceA, faceB), and be positively oriented on the
// sphere; all three tests are exact.
std::string mergedFoldProblem(const MergedMesh& m, const Mesh& a, const Mesh& b);

} // namespace spheremorph::core
