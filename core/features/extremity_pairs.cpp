#include "core/features/extremity_pairs.h"

#include "core/features/alignment.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace spheremorph::core {

namespace {

// sin of the solid-angle-like handedness of p, q, r about c: det(q − p, r − p, c − p) over the
// lengths (0 for a degenerate triple).
double handedness(const Mesh& m, const Eigen::Vector3d& c, int i, int j, int k) {
  const Eigen::Vector3d p = m.V.row(i), q = m.V.row(j), r = m.V.row(k);
  const double len = (q - p).norm() * (r - p).norm() * (c - p).norm();
  return len > 0 ? (q - p).cross(r - p).dot(c - p) / len : 0.0;
}

// The depth-first search of pairExtremities().
class Search {
public:
  Search(const Mesh& a, const Extremities& ea, const Mesh& b, const Extremities& eb, const ExtremityPairingOptions& o)
      : a_(a), b_(b), ea_(ea), eb_(eb), o_(o), ca_(a.V.colwise().mean().transpose()), cb_(b.V.colwise().mean().transpose()),
        na_(static_cast<int>(ea.vertices.size())), nb_(static_cast<int>(eb.vertices.size())),
        match_(static_cast<std::size_t>(na_), -1), used_(static_cast<std::size_t>(nb_), 0) {}

  // The best assignment: for each A tip its B tip or -1. Searched once per scale of B's distances
  // (scaleRatio^k, |k| <= scaleSteps); the most pairs win, then the smallest mean squared
  // mismatch, then the scale nearest 1.
  std::vector<int> run() {
    std::vector<int> best;
    int bestCount = -1;
    double bestMean = 0;
    for (int step = 0; step <= 2 * o_.scaleSteps; ++step) {
      const int k = (step + 1) / 2 * (step % 2 ? 1 : -1);  // 0, 1, −1, 2, −2, ...
      scale_ = std::pow(o_.scaleRatio, k);
      bestCount_ = -1;
      bestError_ = 0;
      best_.assign(static_cast<std::size_t>(na_), -1);
      nodes_ = 0;
      visit(0, 0, 0.0);
      const double mean = bestCount_ > 1 ? bestError_ / (bestCount_ * (bestCount_ - 1) / 2) : 0.0;
      if (bestCount_ > bestCount || (bestCount_ == bestCount && mean < bestMean)) bestCount = bestCount_, bestMean = mean, best = best_;
    }
    return best;
  }

private:
  // How far the geodesic distance between A tips i and j disagrees with their partners' (relative;
  // both in units of their model's √area, B's times the scale searched).
  [[nodiscard]] double mismatch(int i, int j) const {
    const double ga = ea_.geodesic[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    const double gb = scale_ * eb_.geodesic[static_cast<std::size_t>(match_[static_cast<std::size_t>(i)])][static_cast<std::size_t>(match_[static_cast<std::size_t>(j)])];
    return ga + gb > 0 ? 2.0 * (ga - gb) / (ga + gb) : 0.0;
  }

  // Whether A tip i paired with the B tip match_[i] agrees with all pairs before it; adds the
  // squared mismatches to `error`.
  bool consistent(int i, double& error) const {
    const auto tipA = [&](int x) { return ea_.vertices[static_cast<std::size_t>(x)]; };
    const auto tipB = [&](int x) { return eb_.vertices[static_cast<std::size_t>(match_[static_cast<std::size_t>(x)])]; };
    for (int j = 0; j < i; ++j) {
      if (match_[static_cast<std::size_t>(j)] < 0) continue;
      const double r = mismatch(i, j);
      if (std::abs(r) > o_.maxGeodesicMismatch) return false;
      error += r * r;
      for (int k = j + 1; k < i; ++k) {
        if (match_[static_cast<std::size_t>(k)] < 0) continue;
        const double ha = handedness(a_, ca_, tipA(j), tipA(k), tipA(i)), hb = handedness(b_, cb_, tipB(j), tipB(k), tipB(i));
        if (std::abs(ha) >= o_.minOrientation && std::abs(hb) >= o_.minOrientation && ha * hb < 0) return false;
      }
    }
    return true;
  }

  void visit(int i, int count, double error) {
    if (++nodes_ > o_.maxNodes) return;
    if (i == na_) {
      if (count > bestCount_ || (count == bestCount_ && error < bestError_)) bestCount_ = count, bestError_ = error, best_ = match_;
      return;
    }
    if (count + (na_ - i) < bestCount_) return;  // cannot reach the best count any more
    for (int c = 0; c < nb_; ++c) {
      if (used_[static_cast<std::size_t>(c)]) continue;
      match_[static_cast<std::size_t>(i)] = c;
      double e = error;
      if (consistent(i, e)) {
        used_[static_cast<std::size_t>(c)] = 1;
        visit(i + 1, count + 1, e);
        used_[static_cast<std::size_t>(c)] = 0;
      }
    }
    match_[static_cast<std::size_t>(i)] = -1;
    visit(i + 1, count, error);
  }

  const Mesh &a_, &b_;
  const Extremities &ea_, &eb_;
  const ExtremityPairingOptions& o_;
  Eigen::Vector3d ca_, cb_;
  int na_, nb_;
  std::vector<int> match_, best_;
  std::vector<char> used_;
  int bestCount_ = -1;
  double bestError_ = 0;
  long nodes_ = 0;
  double scale_ = 1;
};

} // namespace

FeaturePairs pairExtremities(const Mesh& a, const Extremities& ea, const Mesh& b, const Extremities& eb,
                             const ExtremityPairingOptions& options) {
  FeaturePairs out;
  if (ea.vertices.empty() || eb.vertices.empty()) return out;
  const std::vector<int> match = Search(a, ea, b, eb, options).run();
  for (std::size_t i = 0; i < match.size(); ++i)
    if (match[i] >= 0) out.pairs.push_back({ea.vertices[i], eb.vertices[static_cast<std::size_t>(match[i])], PairOrigin::Auto, true, "extremity"});
  return out;
}

double pairRotationDeg(const Mesh& a, const Mesh& b, const FeaturePairs& pairs, const Eigen::Matrix4d& bToA) {
  const auto n = static_cast<Eigen::Index>(pairs.pairs.size());
  if (n < 3) return 180.0;
  MatX3d from(n, 3), to(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const FeaturePair& p = pairs.pairs[static_cast<std::size_t>(i)];
    from.row(i) = (bToA * b.V.row(p.b).transpose().homogeneous()).head<3>().transpose();
    to.row(i) = a.V.row(p.a);
  }
  return bestFitTurnDeg(from, to);
}

} // namespace spheremorph::core
