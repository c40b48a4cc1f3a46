#include "core/morph/frame_quality.h"

#include <algorithm>
#include <cmath>

namespace spheremorph::core {

namespace {

Eigen::Vector3d faceNormal(const MatX3d& V, const MatX3i& F, Eigen::Index f) {
  const Eigen::Vector3d p0 = V.row(F(f, 0)), p1 = V.row(F(f, 1)), p2 = V.row(F(f, 2));
  return (p1 - p0).cross(p2 - p0);
}

// |len_t / ((1−t)·len_A + t·len_B) − 1| of every edge, once: on a closed oriented manifold each
// edge is one half-edge i → j with i < j and one with i > j.
void edgeStretch(const MatX3d& VA, const MatX3d& VB, const MatX3d& Vt, const MatX3i& F, double t,
                 std::vector<double>& stretch) {
  stretch.reserve(static_cast<std::size_t>(F.rows()) * 3 / 2);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = F(f, k), j = F(f, (k + 1) % 3);
      if (i > j) continue;
      const double expected = (1.0 - t) * (VA.row(i) - VA.row(j)).norm() + t * (VB.row(i) - VB.row(j)).norm();
      if (expected > 0) stretch.push_back(std::abs((Vt.row(i) - Vt.row(j)).norm() / expected - 1.0));
    }
}

// The flip test of METRICS.md on a face's normals at A, at B and at t.
bool normalsFlipped(const Eigen::Vector3d& nA, const Eigen::Vector3d& nB, const Eigen::Vector3d& nT) {
  return nA.dot(nB) > 0 && nT.dot(nA) < 0 && nT.dot(nB) < 0;
}

} // namespace

bool faceFlipped(const MatX3d& VA, const MatX3d& VB, const MatX3d& Vt, const MatX3i& F, Eigen::Index f) {
  return normalsFlipped(faceNormal(VA, F, f), faceNormal(VB, F, f), faceNormal(Vt, F, f));
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(lo), values.end());
  const double low = values[lo];
  const double high = hi == lo ? low : *std::min_element(values.begin() + static_cast<std::ptrdiff_t>(lo) + 1, values.end());
  return low + (pos - static_cast<double>(lo)) * (high - low);
}

FrameQuality measureFrame(const MatX3d& VA, const MatX3d& VB, const MatX3d& Vt, const MatX3i& F, double t) {
  FrameQuality q;
  q.t = t;
  const Eigen::Index nf = F.rows();
  if (nf == 0) return q;
  Eigen::Index flipped = 0, collapsed = 0;
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Eigen::Vector3d nA = faceNormal(VA, F, f), nB = faceNormal(VB, F, f), nT = faceNormal(Vt, F, f);
    if (normalsFlipped(nA, nB, nT)) ++flipped;
    if (0.5 * nT.norm() < 0.1 * ((1.0 - t) * 0.5 * nA.norm() + t * 0.5 * nB.norm())) ++collapsed;
  }
  q.flipped = static_cast<double>(flipped) / static_cast<double>(nf);
  q.collapsed = static_cast<double>(collapsed) / static_cast<double>(nf);
  const double expected = (1.0 - t) * signedVolume(VA, F) + t * signedVolume(VB, F);
  q.volumeRatio = expected != 0 ? signedVolume(Vt, F) / expected : 0.0;
  std::vector<double> stretch;
  edgeStretch(VA, VB, Vt, F, t, stretch);
  q.edgeStretchP99 = percentile(std::move(stretch), 0.99);
  return q;
}

} // namespace spheremorph::core
