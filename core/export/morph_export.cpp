#include "core/export/morph_export.h"

#include "core/io/gltf_writer.h"
#include "core/io/save_mesh.h"
#include "core/morph/interpolate.h"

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
                                  Progress& progress) {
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
    const std::string path = (fs::path(dir) / frameFileName(i, format)).string();
    try {
      saveMesh(interpolateMorph(merged, t), path, progress);
    } catch (const Error& e) {
      if (e.status() != Status::Cancelled) throw;
      result.status = Status::Cancelled;
      return result;
    }
    result.files.push_back(path);
    progress.report(static_cast<double>(i + 1) / frames, "export: frames");
  }
  return result;
}

void writeGltfMorph(const MergedMesh& merged, const std::string& path, Progress& progress) {
  Mesh base = interpolateMorph(merged, 0.0);
  base.name = "spheremorph";
  GltfMorphTarget target;
  target.name = "B";
  target.positionDelta = merged.VB - merged.VA;
  if (merged.NA.rows() == merged.VA.rows() && merged.NB.rows() == merged.VB.rows())
    target.normalDelta = merged.NB - merged.NA;
  const bool binary = fs::path(path).extension() == ".glb";
  const std::string bytes = encodeGltf(base, {target}, binary, progress);
  if (progress.cancelled()) throw Error(Status::Cancelled, "the glTF export was cancelled");
  writeFileAtomically(path, bytes);
}

} // namespace spheremorph::core
