#pragma once
// Exporting a morph: a sequence of frame files, or one glTF 2.0 file with B as a morph target.
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/merge/merged_mesh.h"

#include <string>
#include <vector>

namespace spheremorph::core {

// File format of exported frames.
enum class FrameFormat { Obj, Ply };

// What writeMeshFrames() wrote.
struct FrameExportResult {
  Status status = Status::Ok;        // Cancelled when the progress asked to stop
  std::vector<std::string> files;    // the frame files written, in order
};

// Writes `frames` (>= 2) frames of the morph to `dir` (created if missing) as frame_0000.obj ...
// (or .ply), frame i at t = i/(frames-1): frame 0 is A, the last is B, all with the same
// connectivity. Every file is written under a temporary name and renamed. Throws Error(Failed)
// when a file cannot be written, Error(BadInput) when frames < 2.
FrameExportResult writeMeshFrames(const MergedMesh& merged, int frames, const std::string& dir, FrameFormat format,
                                  Progress& progress = nullProgress());

// Writes the merged mesh as A with B as one morph target (position and normal displacements) to
// a .gltf (embedded base64 buffer) or .glb file, atomically, so any glTF viewer can play the
// morph with its weight slider. Throws Error(Failed) when the file cannot be written and
// Error(Cancelled) when `progress` is cancelled before the file is written (nothing is written then).
void writeGltfMorph(const MergedMesh& merged, const std::string& path, Progress& progress = nullProgress());

// The name of frame i: "frame_0007.obj".
std::string frameFileName(int index, FrameFormat format);

} // namespace spheremorph::core
