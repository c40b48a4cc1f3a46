#pragma once
// Key frames of a morph path, for players that blend neighbouring frames linearly (the window's
// GPU morph, glTF morph targets).
#include "core/common/progress.h"
#include "core/morph/morph_path.h"

#include <vector>

namespace spheremorph::core {

// The path sampled at t = k/K, k = 0..K.
struct PathKeyFrames {
  std::vector<MatX3d> positions, normals;  // K + 1 frames of #Mv x 3
  double deviation = 0;  // max |path − blend of its two key frames| / diagonal at each interval's middle

  [[nodiscard]] int intervals() const { return static_cast<int>(positions.size()) - 1; }
};

// Samples `path` for the first K of 4, 8, 16, 32 whose blend stays within `tolerance` × `diagonal`
// of the path at the middle of every key interval (32 when none does). Throws Error(Cancelled)
// when `progress` is cancelled.
PathKeyFrames samplePathKeyFrames(const MorphPath& path, double diagonal, double tolerance = 1e-3,
                                  Progress& progress = nullProgress());

} // namespace spheremorph::core
