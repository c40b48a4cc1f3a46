#pragma once
// A cache-friendly order of a mesh's vertices: neighbours on the surface end up near each other in
// memory, so that per-vertex sweeps (the sphere map's solver) read their neighbours from cache.
#include "core/mesh/mesh.h"

#include <vector>

namespace spheremorph::core {

// The vertices of V (#V x 3) along a Hilbert curve (CGAL::hilbert_sort, deterministic): order[i] is the old
// index of the vertex that comes i-th.
std::vector<int> spatialVertexOrder(const MatX3d& V);

// V and F renumbered so that new vertex i is old vertex order[i], with the faces sorted by their
// smallest new vertex; only positions, faces and the name are kept.
Mesh reorderedMesh(const Mesh& mesh, const std::vector<int>& order);

} // namespace spheremorph::core
