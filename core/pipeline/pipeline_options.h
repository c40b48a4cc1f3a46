#pragma once
// The options of the whole pipeline and their defaults: the one place both drivers (the CLI's
// `morph` and the GUI's controller) take them from. Feature-based correspondence is on by default,
// since that is what the product is for (`--features none` switches it off).
#include "core/features/feature_map.h"
#include "core/morph/morph_path.h"
#include "core/sphere/sphere_map.h"

namespace spheremorph::core {

// Parameters of the whole pipeline that users set (the GUI's side panel, project files, CLI flags).
struct PipelineOptions {
  InitialMapMethod initialMap = InitialMapMethod::Laplace;  // --init; thesis §2.2.1
  double orientationEpsilon = -1;  // eq. 2.5 margin; < 0: automatic
  double featureEpsilonDeg = 0.5;  // eq. 3.3 arc freedom in degrees (--epsilon-deg)
  bool features = true;            // automatic analysis and alignment (--features auto; off: none)
  bool autoPairs = true;           // pair feature points automatically (off: only the given pairs)
  FeatureMapSolver featureSolver = FeatureMapSolver::Barrier;  // --feature-solver
  PathMethod path = PathMethod::Rigid;  // how the in-betweens move (--path)
  int frameCount = 30;             // frames for export and playback
  bool operator==(const PipelineOptions&) const = default;
};

} // namespace spheremorph::core
