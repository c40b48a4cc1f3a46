#pragma once
// Reading triangle meshes from the formats users have (OBJ+MTL, 3DS, VRML, OFF, PLY, STL, glTF).
#include "core/mesh/mesh.h"

#include <string>
#include <vector>

namespace spheremorph::core {

// How loadMesh() treats what it reads.
struct LoadOptions {
  bool triangulate = true;        // split quads and n-gons into triangles (reported)
  bool weldSeams = true;          // merge vertices split only by normals/UV seams (reported)
};

// A loaded mesh and what the loader had to do to it.
struct LoadResult {
  Mesh mesh;
  std::string format;                 // "obj", "off", "ply", "wrl", ...
  std::vector<std::string> notes;     // e.g. "triangulated 12 quads", "texture x.png not found"
};

// Reads the mesh in `path`, choosing the reader by extension (falling back to content sniffing).
// Throws Error(BadInput, "<file>: <problem>") for a missing, unreadable, empty, truncated or
// malformed file, NaN/Inf or absurd coordinates, and face indices out of range.
LoadResult loadMesh(const std::string& path, const LoadOptions& options = {});

// File extensions (lower case, without dot) that loadMesh() accepts.
std::vector<std::string> supportedMeshExtensions();

} // namespace spheremorph::core
