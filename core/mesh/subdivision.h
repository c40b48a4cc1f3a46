#pragma once
// Larger versions of a mesh for benchmarks and tests: CGAL's Loop subdivision.
#include "core/mesh/mesh.h"

namespace spheremorph::core {

// `iterations` steps of Loop subdivision (CGAL::Subdivision_method_3; 4^iterations times the
// faces, same genus, smoother shape). Keeps only positions, faces and the name (with "×4^n").
Mesh loopSubdivision(const Mesh& mesh, int iterations);

} // namespace spheremorph::core
