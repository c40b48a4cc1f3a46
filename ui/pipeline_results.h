#pragma once
// What the controller keeps per stage, and the options of the whole pipeline (side panel).
#include "core/features/feature_correspondence.h"
#include "core/io/project_file.h"
#include "core/merge/merge_maps.h"
#include "core/morph/map_distortion.h"
#include "core/morph/turned_patches.h"
#include "core/pipeline/pipeline.h"
#include "core/sphere/sphere_map.h"
#include "ui/morph_data.h"
#include "ui/render_data.h"

#include <memory>
#include <vector>

namespace spheremorph::ui {

// The controller's stages: first the results it holds, in dependency order, then the other jobs
// it runs (each job and signal names its stage by this enum; the title is only for display).
enum class Stage {
  SphereA, SphereB, Correspondence, FeatureMap, Merge, Morph,  // results
  LoadA, LoadB, RepairA, RepairB,  // model jobs
  SphereMaps,                      // both sphere maps at once (results SphereA and SphereB)
  Export,                          // mesh frames / glTF of the morph
  Other,                           // a job queued with a title only (tests, tools)
};

// A sphere map with the exact orientation of each face (core::sphereOrientation), for drawing
// flipped triangles red.
struct SphereState {
  core::SphereMapResult map;
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();  // applied to the model before mapping (B: the alignment)
  std::vector<signed char> orientation;  // #F: +1 positive, 0 degenerate, -1 flipped
  int flipped = 0;
  std::shared_ptr<const SurfaceData> surface;  // the map drawn flat, flipped faces red (made on the worker)
};

// Everything the morph needs from the merge, plus the GPU layer's data.
struct MorphState {
  core::MergeResult merge;
  std::shared_ptr<const MorphData> gpu;
  std::shared_ptr<const core::MorphPath> path;  // the rigid path (null: linear)
  bool featureMapUsed = false;  // the maps were made to agree (low-distortion or thesis feature map)
  bool byIndex = false;         // the models share their faces: vertex i of A morphs into vertex i of B
  core::MapDistortion mapDistortion;  // of the merged mesh's map A -> B (METRICS.md)
  std::vector<core::TurnedPatch> turnedParts;  // parts of A the rigid path turns over half a turn
};

// Parameters users need (side panel, QSettings, project files).
using PipelineOptions = core::PipelineOptions;

} // namespace spheremorph::ui
