#pragma once
// Small synthetic meshes with known answers, for tests and examples.
#include "core/mesh/mesh.h"

#include <array>
#include <vector>

namespace spheremorph::core {

// Regular tetrahedron inscribed in the unit sphere (outward faces).
Mesh makeTetrahedron();
// Regular octahedron with vertices at ±e_i.
Mesh makeOctahedron();
// Icosahedron subdivided `levels` times, vertices on the unit sphere (20·4^levels faces).
Mesh makeIcosphere(int levels);
// Closed surface of a union of unit voxels (integer cells), each voxel face split into
// `subdivisions`² quads of two triangles. The cells must not touch only along an edge or corner.
Mesh makeVoxelSurface(const std::vector<std::array<int, 3>>& cells, int subdivisions);
// A "C" (a 3×3 block of voxels without the centre and right-middle cell): genus 0, not
// star-shaped from its centroid.
Mesh makeCShape(int subdivisions);
// A ring of 8 voxels around a hole: genus 1.
Mesh makeVoxelTorus(int subdivisions);

} // namespace spheremorph::core
