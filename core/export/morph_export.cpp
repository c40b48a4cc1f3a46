#include "core/export/morph_export.h"

#include "core/io/gltf_writer.h"
#include "core/io/save_mesh.h"
#include "core/morph/interpolate.h"
#include "core/morph/path_key_frames.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

namespace spheremorph::core {

namespace fs = std::filesystem;

std::string frameFileName(int index, FrameFormat format) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "frame_%04d.%s", index, format == FrameFormat::Obj ? "obj" : "ply");
  return buf;
}

FrameExportResult writeMeshFrames(const MergedMesh& merged, int frames, const std::string& dir, FrameFormat format,
                                  Progress& progress, const MorphPath* path) {
  if (frames < 2) throw Error(Status::BadInput, "a morph needs at least 2 frames (A and B), got " + std::to_string(frames));
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(Status::Failed, "cannot create the folder " + dir + ": " + ec.message());
  FrameExportResult result;
  for (int i = 0; i < frames; ++i) {
    if (progress.cancelled()) {
      result.status = Status::Cancelled;
      return result;
    }
    const double t = static_cast<double>(i) / (frames - 1);
    const std::string file = (fs::path(dir) / frameFileName(i, format)).string();
    const auto start = std::chrono::steady_clock::now();
    const Mesh frame = morphFrame(merged, path, t);
    result.pathSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (progress.cancelled()) {
      result.status = Status::Cancelled;
      return result;
    }
    result.quality.push_back(measureFrame(merged.VA, merged.VB, frame.V, merged.F, t));
    try {
      saveMesh(frame, file, progress);
    } catch (const Error& e) {
      if (e.status() != Status::Cancelled) throw;
      result.status = Status::Cancelled;
      return result;
    }
    result.files.push_back(file);
    progress.report(static_cast<double>(i + 1) / frames, "export: frames");
  }
  return result;
}

FrameExportResult writeGltfMorph(const MergedMesh& merged, const std::string& path, Progress& progress,
                                 const MorphPath* morphPath) {
  FrameExportResult result;
  const auto start = std::chrono::steady_clock::now();
  Mesh base = interpolateMorph(merged, 0.0);
  base.name = "spheremorph";
  PathKeyFrames keys;
  if (morphPath) {
    const double diag = std::max(boundingBoxDiagonal(merged.VA), boundingBoxDiagonal(merged.VB));
    keys = samplePathKeyFrames(*morphPath, diag, 1e-3, progress);
    result.keyDeviation = keys.deviation;
    base.V = keys.positions.front();
    base.N = keys.normals.front();
  } else {
    keys.positions = {merged.VA, merged.VB};
    keys.normals = {base.N, interpolateMorph(merged, 1.0).N};
  }
  result.pathSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<GltfMorphTarget> targets;
  const int K = keys.intervals();
  for (int k = 0; k <= K; ++k) {
    const double t = static_cast<double>(k) / K;
    result.quality.push_back(measureFrame(merged.VA, merged.VB, keys.positions[k], merged.F, t));
    if (k == 0) continue;
    GltfMorphTarget target;
    target.name = K == 1 ? std::string("B") : "t=" + std::to_string(t).substr(0, 6);
    target.positionDelta = keys.positions[k] - base.V;
    if (base.hasNormals() && keys.normals[k].rows() == base.N.rows()) target.normalDelta = keys.normals[k] - base.N;
    targets.push_back(std::move(target));
  }
  const bool binary = fs::path(path).extension() == ".glb";
  const std::string bytes = encodeGltf(base, targets, binary, progress, 2.0);
  if (progress.cancelled()) throw Error(Status::Cancelled, "the glTF export was cancelled");
  writeFileAtomically(path, bytes);
  result.files.push_back(path);
  return result;
}

} // namespace spheremorph::core
