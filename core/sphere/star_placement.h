#pragma once
// Where a vertex re-inserted into a fold-free spherical triangulation can go (just off the vertex
// it had been collapsed into, inside the kernel of its star), and how it then relaxes there.
#include "core/mesh/mesh.h"

#include <vector>

namespace spheremorph::core {

// Places vertex v (its faces vf[v] in F restored, X's other rows fixed) just off u, the vertex it
// was collapsed into, so that every face of v has det > kMinSafeDet: first along the new faces'
// normals at shrinking distances, then, for stars too thin for that line, in 32 directions around
// u. Writes X's row v and returns true, or returns false when no such point was found.
bool placeNearKept(int v, int u, const MatX3i& F, const std::vector<std::vector<int>>& vf, MatX3d& X);

// The normals X_b × X_c of v's faces vf[v] (b, c: the corners after v): n·x is the triple product
// of a face with v at x.
void starNormals(int v, const MatX3i& F, const std::vector<std::vector<int>>& vf, const MatX3d& X,
                 std::vector<Eigen::Vector3d>& out);

// Moves v a few barrier Newton steps (improveVertex, weight mu) towards direction p within its
// star, every face kept above kMinSafeDet.
void relaxInStar(int v, const Eigen::Vector3d& p, double mu, const MatX3i& F, const std::vector<std::vector<int>>& vf,
                 MatX3d& X);

} // namespace spheremorph::core
