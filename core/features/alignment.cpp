#include "core/features/alignment.h"

#include "core/common/parallel_for.h"
#include "core/features/vertex_graph.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

namespace spheremorph::core {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using TriIt = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, TriIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

// One model's surface prepared for closest-point queries.
struct Surface {
  const Mesh* mesh = nullptr;
  std::vector<Triangle> tris;
  std::unique_ptr<Tree> tree;
  MatX3d faceNormal;
  Eigen::VectorXd vertexArea;
  double area = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // principal axes (columns)
  double diagonal = 0;

  explicit Surface(const Mesh& m) : mesh(&m) {
    const MatX3d& V = m.V;
    tris.reserve(m.F.rows());
    faceNormal.resize(m.F.rows(), 3);
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
      const Eigen::Vector3d a = V.row(m.F(f, 0)), b = V.row(m.F(f, 1)), c = V.row(m.F(f, 2));
      tris.emplace_back(Point(a.x(), a.y(), a.z()), Point(b.x(), b.y(), b.z()), Point(c.x(), c.y(), c.z()));
      const Eigen::Vector3d n = (b - a).cross(c - a);
      faceNormal.row(f) = n.norm() > 0 ? Eigen::RowVector3d(n.normalized().transpose()) : Eigen::RowVector3d::Zero();
    }
    tree = std::make_unique<Tree>(tris.begin(), tris.end());
    tree->accelerate_distance_queries();
    // The first query builds the tree and its search structure; made here, it leaves the later
    // queries (from any thread) only reading them.
    if (!tris.empty()) (void)tree->closest_point(tris.front().vertex(0));
    vertexArea = vertexAreas(V, m.F);
    area = vertexArea.sum();
    for (Eigen::Index v = 0; v < V.rows(); ++v) centroid += vertexArea(v) * V.row(v).transpose();
    centroid /= std::max(area, 1e-300);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (Eigen::Index v = 0; v < V.rows(); ++v) {
      const Eigen::Vector3d d = V.row(v).transpose() - centroid;
      cov += vertexArea(v) * d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(0) *= -1;
    diagonal = boundingBoxDiagonal(V);
  }

  // Closest surface point to p and the face it lies on.
  std::pair<Eigen::Vector3d, int> closest(const Eigen::Vector3d& p) const {
    const auto hit = tree->closest_point_and_primitive(Point(p.x(), p.y(), p.z()));
    const int f = static_cast<int>(hit.second - tris.cbegin());
    return {Eigen::Vector3d(hit.first.x(), hit.first.y(), hit.first.z()), f};
  }

  // Evenly spread vertex indices (every k-th vertex).
  std::vector<int> samples(int count) const {
    const int n = mesh->vertexCount();
    std::vector<int> s;
    if (count >= n) {
      for (int v = 0; v < n; ++v) s.push_back(v);
      return s;
    }
    for (int i = 0; i < count; ++i) s.push_back(static_cast<int>(static_cast<long long>(i) * n / count));
    return s;
  }
};

// A similarity transform x -> s R x + t.
struct Similarity {
  double s = 1;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  [[nodiscard]] Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return s * (R * x) + t; }
  [[nodiscard]] Eigen::Vector3d inverse(const Eigen::Vector3d& y) const { return R.transpose() * (y - t) / s; }
  [[nodiscard]] Eigen::Matrix4d matrix() const {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = s * R;
    m.topRightCorner<3, 1>() = t;
    return m;
  }
};

// Symmetric point-to-plane ICP with fixed scale; returns the mean correspondence distance / diagonal.
double refine(const Surface& A, const Surface& B, const std::vector<int>& sa, const std::vector<int>& sb,
              int iterations, double tolerance, double trim, Similarity& T, int* used = nullptr) {
  const Eigen::Vector3d c = A.centroid;
  std::vector<Eigen::Matrix<double, 6, 1>> J;
  std::vector<double> r, dist;
  double mean = 0;
  int it = 0;
  for (; it <= iterations; ++it) {
    J.clear();
    r.clear();
    dist.clear();
    for (int v : sb) {  // B samples onto A
      const Eigen::Vector3d p = T.apply(B.mesh->V.row(v).transpose());
      const auto [q, f] = A.closest(p);
      const Eigen::Vector3d n = A.faceNormal.row(f).transpose();
      Eigen::Matrix<double, 6, 1> j;
      j << (p - c).cross(n), n;
      J.push_back(j);
      r.push_back((p - q).dot(n));
      dist.push_back((p - q).norm());
    }
    for (int v : sa) {  // A samples onto B (B's point moves)
      const Eigen::Vector3d pa = A.mesh->V.row(v).transpose();
      const auto [qb, f] = B.closest(T.inverse(pa));
      const Eigen::Vector3d q = T.apply(qb);
      const Eigen::Vector3d n = T.R * B.faceNormal.row(f).transpose();
      Eigen::Matrix<double, 6, 1> j;
      j << (q - c).cross(n), n;
      J.push_back(j);
      r.push_back((q - pa).dot(n));
      dist.push_back((q - pa).norm());
    }
    std::vector<double> sorted = dist;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted[sorted.size() / 2];
    mean = 0;
    for (double d : dist) mean += d;
    mean /= std::max<std::size_t>(dist.size(), 1);
    if (it == iterations) break;
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    for (std::size_t i = 0; i < J.size(); ++i) {
      if (median > 0 && dist[i] > trim * median) continue;
      H += J[i] * J[i].transpose();
      g += J[i] * r[i];
    }
    H.diagonal().array() += 1e-12 * (H.trace() + 1e-300);
    const Eigen::Matrix<double, 6, 1> x = H.ldlt().solve(-g);
    if (!x.allFinite()) break;
    const Eigen::Vector3d w = x.head<3>(), tau = x.tail<3>();
    const double angle = w.norm();
    const Eigen::Matrix3d Ri = angle > 0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
    T.R = Ri * T.R;
    T.t = Ri * (T.t - c) + c + tau;
    if (angle + tau.norm() / A.diagonal < tolerance) {
      ++it;
      break;
    }
  }
  if (used) *used = it;
  return mean / A.diagonal;
}

// One rotation hypothesis after its short ICP.
struct Outcome {
  double score = 1e300;
  Similarity T;
  bool fromRegions = false;
  double matchingSeconds = 0;
};

// The angle (degrees) of the rotation that best fits the guide's B points, moved by T, onto its A
// points.
double guideTurn(const Similarity& T, const AlignmentOptions& o) {
  MatX3d moved(o.guideB.rows(), 3);
  for (Eigen::Index i = 0; i < o.guideB.rows(); ++i) moved.row(i) = T.apply(o.guideB.row(i).transpose()).transpose();
  return bestFitTurnDeg(moved, o.guideA);
}

// The hypothesis to refine: `best` (the lowest score), unless the guide points fit it only turned
// by more than guideMaxRotationDeg; then the lowest-scoring one within ambiguityRatio of it that
// they fit, if any.
int guidedChoice(const std::vector<Outcome>& outcomes, int best, const AlignmentOptions& o) {
  if (best < 0 || o.guideA.rows() < 3 || o.guideA.rows() != o.guideB.rows()) return best;
  const auto at = [&](int h) -> const Outcome& { return outcomes[static_cast<std::size_t>(h)]; };
  if (guideTurn(at(best).T, o) <= o.guideMaxRotationDeg) return best;
  int chosen = best;
  for (int h = 0; h < static_cast<int>(outcomes.size()); ++h)
    if (at(h).score <= o.ambiguityRatio * at(best).score && (chosen == best || at(h).score < at(chosen).score) &&
        guideTurn(at(h).T, o) <= o.guideMaxRotationDeg)
      chosen = h;
  return chosen;
}

} // namespace

double bestFitTurnDeg(const MatX3d& from, const MatX3d& to) {
  const Eigen::Matrix3d R = Eigen::umeyama(Eigen::Matrix3Xd(from.transpose()), Eigen::Matrix3Xd(to.transpose()), false)
                                .topLeftCorner<3, 3>();
  return std::acos(std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / M_PI;
}

Eigen::Matrix4d fitSimilarity(const MatX3d& from, const MatX3d& to, const Eigen::VectorXd& w, double fixedScale) {
  const double W = std::max(w.sum(), 1e-300);
  const Eigen::Vector3d mf = (from.transpose() * w) / W, mt = (to.transpose() * w) / W;
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  double varF = 0;
  for (Eigen::Index i = 0; i < from.rows(); ++i) {
    const Eigen::Vector3d f = from.row(i).transpose() - mf, t = to.row(i).transpose() - mt;
    S += w(i) * t * f.transpose();
    varF += w(i) * f.squaredNorm();
  }
  S /= W;
  varF /= W;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
  const Eigen::Matrix3d R = svd.matrixU() * D * svd.matrixV().transpose();
  const double s = fixedScale > 0 ? fixedScale : (svd.singularValues().asDiagonal() * D).trace() / std::max(varF, 1e-300);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = s * R;
  m.topRightCorner<3, 1>() = mt - s * R * mf;
  return m;
}

Eigen::Matrix4d alignByIndex(const Mesh& a, const Mesh& b) {
  const Eigen::VectorXd w = vertexAreas(a.V, a.F);
  const double areaB = vertexAreas(b.V, b.F).sum();
  if (a.V.rows() != b.V.rows() || w.sum() <= 0 || areaB <= 0)
    throw Error(Status::BadInput, "alignByIndex needs two meshes of the same vertices with non-zero area");
  return fitSimilarity(b.V, a.V, w, std::sqrt(w.sum() / areaB));
}

AlignmentResult computeAlignment(const Mesh& a, const RegionGraph& graphA, const FeatureRegions& regionsA,
                                 const Mesh& b, const RegionGraph& graphB, const FeatureRegions& regionsB,
                                 const AlignmentOptions& options, Progress& progress) {
  AlignmentResult res;
  if (a.faceCount() == 0 || b.faceCount() == 0) {
    res.status = Status::BadInput;
    res.message = "alignment needs two non-empty meshes";
    return res;
  }
  progress.report(0.0, "alignment: preparing surfaces");
  const Surface A(a), B(b);
  if (A.area <= 0 || B.area <= 0) {
    res.status = Status::BadInput;
    res.message = "alignment needs meshes with non-zero area";
    return res;
  }
  const double scale = std::sqrt(A.area / B.area);
  const std::vector<int> sa = A.samples(options.hypothesisSamples), sb = B.samples(options.hypothesisSamples);

  // Every signed permutation of the principal axes that gives a proper rotation.
  std::vector<Similarity> starts;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms)
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
      for (int k = 0; k < 3; ++k) P(k, p[k]) = (signs >> k & 1) ? -1.0 : 1.0;
      const Eigen::Matrix3d R = A.axes * P * B.axes.transpose();
      if (R.determinant() < 0) continue;
      Similarity T;
      T.s = scale;
      T.R = R;
      T.t = A.centroid - scale * R * B.centroid;
      starts.push_back(T);
    }
  res.hypotheses = static_cast<int>(starts.size());

  // Each hypothesis is refined independently (on every core); the best is then picked in order, so
  // the choice does not depend on the number of threads.
  std::vector<Outcome> outcomes(starts.size());
  std::atomic<bool> stop{false};
  std::atomic<int> done{0};
  parallelFor(static_cast<int>(starts.size()), parallelThreads(), [&](int h, int worker) {
    if (worker == 0) {
      progress.report(0.05 + 0.55 * done.load() / starts.size(), "alignment: rotation hypotheses");
      if (progress.cancelled()) stop.store(true);
    }
    if (stop.load()) return;
    Outcome& out = outcomes[h];
    std::vector<std::pair<Similarity, bool>> candidates{{starts[h], false}};
    // The matched region centroids give a second start for this hypothesis.
    const auto tm = std::chrono::steady_clock::now();
    const RegionMatching m = computeRegionMatching(graphA, graphB, starts[h].matrix(), {}, options.matching);
    out.matchingSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - tm).count();
    std::vector<int> pairs;
    for (std::size_t j = 0; j < m.matchOfB.size(); ++j)
      if (m.matchOfB[j] >= 0) pairs.push_back(static_cast<int>(j));
    if (pairs.size() >= 3) {
      MatX3d from(pairs.size(), 3), to(pairs.size(), 3);
      Eigen::VectorXd w(pairs.size());
      for (std::size_t i = 0; i < pairs.size(); ++i) {
        const RegionNode& nb = graphB.nodes[pairs[i]];
        const RegionNode& na = graphA.nodes[m.matchOfB[pairs[i]]];
        from.row(i) = nb.centroid.transpose();
        to.row(i) = na.centroid.transpose();
        w(i) = std::min(nb.areaFraction, na.areaFraction);
      }
      Eigen::JacobiSVD<MatX3d> spread(from.rowwise() - from.colwise().mean());
      if (spread.singularValues()(1) > 1e-6 * B.diagonal) {
        const Eigen::Matrix4d M = fitSimilarity(from, to, w, scale);
        Similarity T;
        T.s = scale;
        T.R = M.topLeftCorner<3, 3>() / scale;
        T.t = M.topRightCorner<3, 1>();
        candidates.push_back({T, true});
      }
    }
    for (auto& [T, fromRegions] : candidates) {
      const double score = refine(A, B, sa, sb, options.hypothesisIterations, options.tolerance, options.trim, T);
      if (score < out.score) {
        out.score = score;
        out.T = T;
        out.fromRegions = fromRegions;
      }
    }
    ++done;
  });
  if (stop.load() || progress.cancelled()) {
    res.status = Status::Cancelled;
    res.message = "cancelled";
    return res;
  }
  double bestScore = 1e300;
  Similarity best;
  for (std::size_t h = 0; h < outcomes.size(); ++h) {
    res.matchingSeconds += outcomes[h].matchingSeconds;
    if (outcomes[h].score < bestScore) {
      bestScore = outcomes[h].score;
      best = outcomes[h].T;
      res.chosenHypothesis = static_cast<int>(h);
      res.fromRegionCentroids = outcomes[h].fromRegions;
    }
  }
  if (const int h = guidedChoice(outcomes, res.chosenHypothesis, options); h != res.chosenHypothesis) {
    res.guideTurnDeg = Eigen::AngleAxisd(outcomes[h].T.R * best.R.transpose()).angle() * 180 / M_PI;
    res.chosenByGuide = true;
    res.chosenHypothesis = h;
    res.fromRegionCentroids = outcomes[h].fromRegions;
    best = outcomes[h].T;
  }
  res.score = res.chosenHypothesis >= 0 ? outcomes[static_cast<std::size_t>(res.chosenHypothesis)].score : bestScore;
  for (const Outcome& o : outcomes) {
    const double turn = Eigen::AngleAxisd(o.T.R * best.R.transpose()).angle() * 180 / M_PI;
    if (turn > 20 && o.score < 1e300 && (res.runnerUpScore == 0 || o.score < res.runnerUpScore))
      res.runnerUpScore = o.score, res.runnerUpTurnDeg = turn;
    res.ambiguous = res.ambiguous || (turn >= 90 && o.score <= options.ambiguityRatio * res.score);
  }
  logTo(options.log, LogLevel::Debug,
        "alignment: hypothesis " + std::to_string(res.chosenHypothesis) + " of " + std::to_string(res.hypotheses) +
            " wins (mean distance " + std::to_string(res.score) + " of A's diagonal)");

  progress.report(0.6, "alignment: ICP refinement");
  const std::vector<int> fa = A.samples(options.samples), fb = B.samples(options.samples);
  refine(A, B, fa, fb, options.iterations, options.tolerance, options.trim, best, &res.iterations);
  // RMS of the symmetric closest-point distances over the refinement samples.
  double sum = 0;
  for (int v : fb) sum += (A.closest(best.apply(b.V.row(v).transpose())).first - best.apply(b.V.row(v).transpose())).squaredNorm();
  for (int v : fa) {
    const Eigen::Vector3d pa = a.V.row(v).transpose();
    sum += (best.apply(B.closest(best.inverse(pa)).first) - pa).squaredNorm();
  }
  res.rmsDistance = std::sqrt(sum / (fa.size() + fb.size())) / A.diagonal;
  res.scale = best.s;
  res.rotation = best.R;
  res.translation = best.t;
  res.transform = best.matrix();

  // Overlap of the reduced regions in the aligned frame, then the final region matching.
  progress.report(0.9, "alignment: region overlap");
  const int ka = static_cast<int>(graphA.nodes.size()), kb = static_cast<int>(graphB.nodes.size());
  if (static_cast<int>(regionsA.label.size()) == a.vertexCount() && static_cast<int>(regionsB.label.size()) == b.vertexCount() &&
      ka > 0 && kb > 0) {
    res.overlap = Eigen::MatrixXd::Zero(kb, ka);
    Eigen::VectorXd rowSum = Eigen::VectorXd::Zero(kb);
    for (int v = 0; v < b.vertexCount(); ++v) {
      const Eigen::Vector3d p = best.apply(b.V.row(v).transpose());
      const auto [q, f] = A.closest(p);
      int corner = a.F(f, 0);
      for (int k = 1; k < 3; ++k)
        if ((a.V.row(a.F(f, k)).transpose() - q).squaredNorm() < (a.V.row(corner).transpose() - q).squaredNorm())
          corner = a.F(f, k);
      const int lb = regionsB.label[v], la = regionsA.label[corner];
      if (lb < kb && la < ka) {
        res.overlap(lb, la) += B.vertexArea(v);
        rowSum(lb) += B.vertexArea(v);
      }
    }
    for (int j = 0; j < kb; ++j)
      if (rowSum(j) > 0) res.overlap.row(j) /= rowSum(j);
    const auto tm = std::chrono::steady_clock::now();
    res.matching = computeRegionMatching(graphA, graphB, res.transform, res.overlap, options.matching);
    res.matchingSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - tm).count();
  }
  std::ostringstream msg;
  msg << "aligned with scale " << res.scale << ", RMS distance " << res.rmsDistance * 100 << "% of A's diagonal";
  res.message = msg.str();
  progress.report(1.0, "alignment");
  return res;
}

} // namespace spheremorph::core
