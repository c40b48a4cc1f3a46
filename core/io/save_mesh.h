#pragma once
// Writing triangle meshes (OBJ with MTL, PLY, glTF 2.0), always atomically.
#include "core/common/progress.h"
#include "core/mesh/mesh.h"

#include <functional>
#include <iosfwd>
#include <string>

namespace spheremorph::core {

// Writes `mesh` to `path`, choosing the format by extension: .obj (with .mtl when the mesh has
// materials), .ply (binary little-endian), .gltf (embedded buffer) or .glb, .off.
// The file is written under a temporary name and renamed, so a failure never leaves half a file.
// Throws Error(Failed, ...) when the file cannot be written or the extension is unknown, and
// Error(Cancelled, ...) when `progress` is cancelled during a long write (nothing is written then).
void saveMesh(const Mesh& mesh, const std::string& path, Progress& progress = nullProgress());

// Writes `bytes` to `path` through a temporary file in the same folder and an atomic rename.
void writeFileAtomically(const std::string& path, const std::string& bytes);

// The same for what `write` puts into the stream, as it goes; when `write` throws, no file is left
// and the exception passes on.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

} // namespace spheremorph::core
