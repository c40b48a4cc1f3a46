#pragma once
// The options of the whole pipeline and their defaults: the one place both drivers (the CLI's
// `morph` and the GUI's controller) take them from. Feature-based correspondence is on by default,
// since that is what the product is for (`--features none` switches it off).
#include "core/features/feature_map.h"
#include "core/features/feature_pairs.h"
#include "core/sphere/sphere_map.h"

#include <string>

namespace spheremorph::core {

// How the in-betweens are made.
enum class PathMethod {
  Rigid,   // as-rigid-as-possible: every face turns and stretches on its own (morph_path.h; default)
  Linear,  // every vertex moves on the straight line from A to B (the thesis)
};

// "rigid" / "linear".
const char* pathMethodName(PathMethod method);
// Parses "rigid" or "linear"; false for anything else (method unchanged).
bool parsePathMethod(const std::string& text, PathMethod& method);

// "relaxed" / "exact": the merged mesh's overlay, relaxed or not (--overlay).
const char* overlayName(bool relaxed);
// Parses "relaxed" or "exact"; false for anything else (relaxed unchanged).
bool parseOverlay(const std::string& text, bool& relaxed);

// "index" / "map": two models with the same faces paired vertex by vertex, or mapped (--same-mesh).
const char* sameMeshName(bool byIndex);
// Parses "index" or "map"; false for anything else (byIndex unchanged).
bool parseSameMesh(const std::string& text, bool& byIndex);

// How the inter-surface map stage makes B's map agree with A's (--map).
enum class InterSurfaceMethod {
  LowDistortion,  // distortion between the two surfaces minimised, every pair exact (low_distortion_map.h)
  Thesis,         // the thesis's ε-constrained feature map (§3.2.4), kept for comparison
};

// The method's name on the command line and in reports ("low-distortion", "thesis").
const char* interSurfaceMethodName(InterSurfaceMethod method);
// Parses such a name; returns false for an unknown one.
bool parseInterSurfaceMethod(const std::string& name, InterSurfaceMethod& out);

// Parameters of the whole pipeline that users set (the GUI's side panel, project files, CLI flags).
struct PipelineOptions {
  InitialMapMethod initialMap = InitialMapMethod::Progressive;  // multi-resolution start (sphere_map.h)
  double orientationEpsilon = -1;  // eq. 2.5 margin; < 0: automatic
  double featureEpsilonDeg = 0.5;  // eq. 3.3 arc freedom in degrees (--epsilon-deg)
  bool features = true;            // automatic analysis and alignment (--features auto; off: none)
  bool autoPairs = true;           // pair automatically (off: only the given pairs)
  AutoPairMethod pairMethod = AutoPairMethod::Extremities;  // ... how (--auto-pairs)
  FeatureMapSolver featureSolver = FeatureMapSolver::Barrier;  // --feature-solver (thesis map)
  InterSurfaceMethod map = InterSurfaceMethod::LowDistortion;   // --map
  PathMethod path = PathMethod::Rigid;  // how the in-betweens move (--path)
  double maxError = 0;             // compact merged mesh within this fraction of the diagonals; 0: exact (--max-error)
  bool relaxOverlay = true;        // relax the merged vertices within their hosts (--overlay relaxed)
  // Two models with the same faces (poses or edits of one mesh) morph vertex i of A into vertex i
  // of B, unless a given pair says otherwise (--same-mesh index; map: mapped as any two models).
  bool sameMeshByIndex = true;
  int frameCount = 30;             // frames for export and playback
  bool operator==(const PipelineOptions&) const = default;
};

} // namespace spheremorph::core
