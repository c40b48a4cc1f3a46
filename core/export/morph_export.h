#pragma once
// Exporting a morph: a sequence of frame files, or one glTF 2.0 file with B as a morph target.
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/merge/merged_mesh.h"
#include "core/morph/frame_quality.h"
#include "core/morph/morph_path.h"

#include <string>
#include <vector>

namespace spheremorph::core {

// File format of exported frames.
enum class FrameFormat { Obj, Ply };

// What writeMeshFrames() wrote.
struct FrameExportResult {
  Status status = Status::Ok;        // Cancelled when the progress asked to stop
  std::vector<std::string> files;    // the frame files written, in order
  std::vector<FrameQuality> quality; // one entry per written frame (../shared/METRICS.md)
  double pathSeconds = 0;            // time spent evaluating the path's frames (not writing them)
  double keyDeviation = 0;           // glTF: max distance of the blended key frames from the path
                                     // at the middle of each key interval / bounding-box diagonal
};

// Writes `frames` (>= 2) frames of the morph to `dir` (created if missing) as frame_0000.obj ...
// (or .ply), frame i at t = i/(frames-1): frame 0 is A, the last is B, all with the same
// connectivity, along `path` (null: the linear morph). Every file is written under a temporary
// name and renamed. Throws Error(Failed) when a file cannot be written, Error(BadInput) when
// frames < 2.
FrameExportResult writeMeshFrames(const MergedMesh& merged, int frames, const std::string& dir, FrameFormat format,
                                  Progress& progress = nullProgress(), const MorphPath* path = nullptr);

// Writes the merged mesh as A with the morph as morph targets (position and normal displacements)
// and an animation of their weights to a .gltf (embedded base64 buffer) or .glb file, atomically,
// so any glTF viewer plays the morph. Linear (`morphPath` null): one target, B. Along a path: K key
// frames t = k/K as K targets played in turn, K the first of 4, 8, 16, 32 whose linear blend stays
// within 0.1 % of the diagonal of the path at the middle of every key interval (else 32). The
// result's quality has one entry per key frame. Throws Error(Failed) when the file cannot be
// written and Error(Cancelled) when `progress` is cancelled before the file is written (nothing is
// written then).
FrameExportResult writeGltfMorph(const MergedMesh& merged, const std::string& path, Progress& progress = nullProgress(),
                                 const MorphPath* morphPath = nullptr);

// The name of frame i: "frame_0007.obj".
std::string frameFileName(int index, FrameFormat format);

} // namespace spheremorph::core
