#pragma once
// A folder of computed spherical maps, keyed by the mesh's content and the map's options.
#include "core/mesh/mesh.h"

#include <cstdint>
#include <string>

namespace spheremorph::core {

// 64-bit FNV-1a hash of the vertex positions, the faces and `salt` (the options that change the map).
std::uint64_t sphereCacheKey(const MatX3d& V, const MatX3i& F, const std::string& salt);

// The file that holds the map for `key` in `dir` ("<dir>/sphere-<16 hex digits>.bin").
std::string sphereCachePath(const std::string& dir, std::uint64_t key);

// Reads a cached map with #V rows; returns false when absent, unreadable or of another size.
bool loadCachedSphere(const std::string& path, int vertexCount, int faceCount, MatX3d& sphere);

// Writes a map to the cache (atomically; creates the folder). Returns false on failure.
bool storeCachedSphere(const std::string& path, const MatX3d& sphere, int faceCount);

} // namespace spheremorph::core
