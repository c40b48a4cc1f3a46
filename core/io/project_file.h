#pragma once
// A Spheremorph project as data: the two models, the pipeline's options, the feature pairs and
// the view. Plain C++ (the GUI writes it with QSaveFile); JSON on disk.
#include "core/features/feature_pairs.h"
#include "core/pipeline/pipeline_options.h"

#include <array>
#include <string>

namespace spheremorph::core {

// Camera of the viewer: orbit target, distance and rotation quaternion (w, x, y, z).
struct ProjectCamera {
  std::array<double, 3> target{0, 0, 0};
  double distance = 3;
  std::array<double, 4> rotation{1, 0, 0, 0};
  bool operator==(const ProjectCamera&) const = default;
};

// Everything a saved project holds.
struct ProjectFile {
  std::string modelA, modelB;  // paths as written (relative to the project's folder when saved)
  PipelineOptions options;
  bool pairsEdited = false;    // `pairs` replace the automatic ones (the user edited them)
  FeaturePairs pairs;
  std::string view;            // view key ("morph", "features", ...); empty: the default
  double t = 0;                // morph parameter
  bool hasCamera = false;
  ProjectCamera camera;
  bool operator==(const ProjectFile&) const = default;
};

// The project as JSON text (format "spheremorph-project", version 1).
std::string encodeProject(const ProjectFile& project);
// Parses project JSON. Throws Error(BadInput, "<fileName>: ...") naming the first problem
// (not JSON, another format or a newer version, a missing model, a malformed option or pair).
ProjectFile decodeProject(const std::string& text, const std::string& fileName = "project");

// `path` relative to `folder` when it lies inside it, else absolute (for portable projects).
std::string pathRelativeTo(const std::string& path, const std::string& folder);
// `path` resolved against `folder` when it is relative.
std::string pathResolvedFrom(const std::string& path, const std::string& folder);

} // namespace spheremorph::core
