#pragma once
// The stages of a morph, in dependency order, and the keys their results are stored under.
#include <cstdint>

namespace spheremorph::core {

// The stages of the pipeline (issue 16): what a driver asks for and what a result belongs to.
enum class StageId {
  Load,             // read a model file
  Validate,         // closed, manifold, genus 0, outward (repair is an explicit action that makes a new model)
  Analysis,         // per model: concavity, regions, region graph, feature points (thesis §3.2.1–3.2.3)
  Correspondence,   // alignment of B to A and the feature pairs (thesis §3.2.3, Algorithm 4)
  SphereMap,        // per model: fold-free sphere map (thesis §2.2)
  InterSurfaceMap,  // both maps made to agree: the low-distortion map (default) or the thesis feature map (§3.2.4)
  Merge,            // the overlay of both maps: one mesh that is A and B (thesis §2.3)
  MorphPath,        // the as-rigid-as-possible path of the merged mesh (core/morph/morph_path.h)
  Export,           // frames or a glTF morph
};

// Short lower-case name of a stage ("load", "sphere map", ...), for messages and reports.
const char* stageName(StageId stage);

// A stage result's key: a hash of the stage's options and of the keys of the results it used.
using StageKey = std::uint64_t;

} // namespace spheremorph::core
