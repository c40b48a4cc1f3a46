#pragma once
// The validity check every merged mesh must pass before it is used.
#include "core/mesh/mesh.h"

#include <string>

namespace spheremorph::core {

// Why faces F over `vertexCount` vertices are not one closed, oriented, manifold surface of Euler
// characteristic 2 without degenerate faces or unused vertices; "" when they are.
std::string mergedMeshProblem(const MatX3i& F, int vertexCount);

} // namespace spheremorph::core
