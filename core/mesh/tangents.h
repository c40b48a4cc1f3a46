#pragma once
// Per-vertex tangent frames for tangent-space normal maps, from UVs and normals.
#include "core/mesh/mesh.h"

namespace spheremorph::core {

// Per-vertex tangents with handedness (#V x 4: unit xyz orthogonal to the normal, w = ±1 so that
// the bitangent is w·(n × t)), in the manner of MikkTSpace (Mikkelsen 2008, "Simulation of
// wrinkled surfaces revisited"): each face's UV-derivative tangent and bitangent are accumulated
// at its corners weighted by the corner angle, then Gram-Schmidt orthogonalised against the
// vertex normal. N may be empty (area-weighted normals are used). Returns an empty matrix when
// UV does not have one row per vertex. Vertices whose faces have no UV extent get a tangent
// perpendicular to the normal, w = +1.
MatX4d computeTangents(const MatX3d& V, const MatX3i& F, const MatX3d& N, const MatX2d& UV);

// The mesh with T filled by computeTangents() when it has UVs (unchanged otherwise).
Mesh withTangents(Mesh mesh);

} // namespace spheremorph::core
