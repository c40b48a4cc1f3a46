#include "core/morph/path_key_frames.h"

#include <algorithm>

namespace spheremorph::core {

PathKeyFrames samplePathKeyFrames(const MorphPath& path, double diagonal, double tolerance, Progress& progress) {
  const double scale = diagonal > 0 ? diagonal : 1.0;
  PathKeyFrames keys;
  for (int K = 4;; K *= 2) {
    keys = {};
    for (int k = 0; k <= K; ++k) {
      if (progress.cancelled()) throw Error(Status::Cancelled, "sampling the morph path was cancelled");
      const double t = static_cast<double>(k) / K;
      keys.positions.push_back(path.positions(t));
      keys.normals.push_back(path.normals(t));
      progress.report(0.5 * k / K, "morph path: key frames");
    }
    for (int k = 0; k < K; ++k) {
      if (progress.cancelled()) throw Error(Status::Cancelled, "sampling the morph path was cancelled");
      const MatX3d mid = path.positions((k + 0.5) / K);
      const double d = (mid - 0.5 * (keys.positions[k] + keys.positions[k + 1])).rowwise().norm().maxCoeff();
      keys.deviation = std::max(keys.deviation, d / scale);
    }
    if (keys.deviation <= tolerance || K >= 32) return keys;
  }
}

} // namespace spheremorph::core
