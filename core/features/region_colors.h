#pragma once
// Feature regions as vertex colours, and a PLY writer for coloured meshes (Mesh has no colours).
#include "core/features/feature_regions.h"
#include "core/mesh/mesh.h"

#include <array>
#include <string>

namespace spheremorph::core {

// A distinct RGB colour for region `index` (golden-angle hues; the same index always gives the same colour).
std::array<unsigned char, 3> regionColour(int index);

// #V x 3 colours in [0, 1] painting every vertex with its region's colour.
MatX3d regionVertexColours(const FeatureRegions& regions);

// Writes `mesh` with per-vertex colours C (#V x 3 in [0, 1]) as binary little-endian PLY,
// atomically. Throws Error(Failed) when the file cannot be written.
void saveColouredPly(const Mesh& mesh, const MatX3d& C, const std::string& path);

} // namespace spheremorph::core
