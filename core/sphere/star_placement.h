#pragma once
// Where a vertex re-inserted into a fold-free spherical triangulation can go: just off the vertex
// it had been collapsed into, inside the kernel of its star.
#include "core/mesh/mesh.h"

#include <vector>

namespace spheremorph::core {

// Places vertex v (its faces vf[v] in F restored, X's other rows fixed) just off u, the vertex it
// was collapsed into, so that every face of v has det > kMinSafeDet: first along the new faces'
// normals at shrinking distances, then, for stars too thin for that line, in 32 directions around
// u. Writes X's row v and returns true, or returns false when no such point was found.
bool placeNearKept(int v, int u, const MatX3i& F, const std::vector<std::vector<int>>& vf, MatX3d& X);

} // namespace spheremorph::core
