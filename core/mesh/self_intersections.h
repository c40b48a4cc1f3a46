#pragma once
// Counting the pairs of faces of a mesh that cross each other (CGAL PMP self_intersections, exact
// predicates): how far an in-between passes through itself.
#include "core/mesh/mesh.h"

#include <cstdint>

namespace spheremorph::core {

// Number of pairs of faces of (V, F) that intersect other than in a shared vertex or edge.
std::int64_t countSelfIntersections(const MatX3d& V, const MatX3i& F);

} // namespace spheremorph::core
