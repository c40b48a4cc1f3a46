#include "core/sphere/vertex_barrier.h"

#include "core/common/parallel_for.h"
#include "core/sphere/certify.h"
#include "core/sphere/global_newton.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace spheremorph::core {

namespace {

// The change of the local objective p·x + mu Σ log(n_k·x − eps_k) from x to y, given the slacks
// s_k = n_k·x − eps_k at x: one logarithm of the product of the slack ratios instead of one per
// face (the ratios stay within a few orders of magnitude, so the product cannot overflow).
// −infinity when y leaves the feasible set.
double localChange(const Eigen::Vector3d& x, const Eigen::Vector3d& y, const Eigen::Vector3d& p,
                   const Eigen::Vector3d* n, const double* eps, const double* slack, int count, double mu,
                   const double* w) {
  if (w) {
    // Faces of weight 1 (all but those below their margins) share one logarithm.
    double sum = 0, unit = 1.0;
    for (int k = 0; k < count; ++k) {
      const double s = n[k].dot(y) - eps[k];
      if (!(s > 0)) return -std::numeric_limits<double>::infinity();
      if (w[k] == 1.0) unit *= s / slack[k];
      else sum += w[k] * std::log(s / slack[k]);
      if (unit > 1e150 || unit < 1e-150) {
        sum += std::log(unit);
        unit = 1.0;
      }
    }
    return p.dot(y - x) + mu * (sum + std::log(unit));
  }
  double ratio = 1.0;
  for (int k = 0; k < count; ++k) {
    const double s = n[k].dot(y) - eps[k];
    if (!(s > 0)) return -std::numeric_limits<double>::infinity();
    ratio *= s / slack[k];
    if (ratio > 1e150 || ratio < 1e-150) {  // renormalise long products (high valence)
      double rest = 0;
      for (int j = 0; j < count; ++j) {
        const double sj = n[j].dot(y) - eps[j];
        if (!(sj > 0)) return -std::numeric_limits<double>::infinity();
        rest += std::log(sj / slack[j]);
      }
      return p.dot(y - x) + mu * rest;
    }
  }
  return p.dot(y - x) + mu * std::log(ratio);
}

// Solves the symmetric 2 x 2 system [a b; b c] d = r; false when it is singular.
bool solve2(double a, double b, double c, const Eigen::Vector2d& r, Eigen::Vector2d& d) {
  const double det = a * c - b * b;
  if (!(std::abs(det) > 1e-300)) return false;
  d = Eigen::Vector2d(c * r.x() - b * r.y(), a * r.y() - b * r.x()) / det;
  return d.allFinite();
}

} // namespace

double improveVertex(Eigen::Vector3d& x, const Eigen::Vector3d& p, const Eigen::Vector3d* n, const double* eps,
                     int count, double mu, int maxNewton, const double* w) {
  constexpr int kStack = 64;
  double stackSlack[kStack];
  std::vector<double> heapSlack;
  double* slack = stackSlack;
  if (count > kStack) {
    heapSlack.resize(count);
    slack = heapSlack.data();
  }
  for (int k = 0; k < count; ++k) {
    slack[k] = n[k].dot(x) - eps[k];
    if (!(slack[k] > 0)) return 0.0;
  }
  double gained = 0.0;
  for (int it = 0; it < maxNewton; ++it) {
    Eigen::Vector3d g = p;
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    for (int k = 0; k < count; ++k) {
      const Eigen::Vector3d q = n[k] / slack[k];
      const double m = w ? mu * w[k] : mu;
      g += m * q;
      H.noalias() -= m * q * q.transpose();
    }
    // Tangent basis at x.
    Eigen::Vector3d t1 = std::abs(x.x()) < 0.9 ? Eigen::Vector3d::UnitX().cross(x) : Eigen::Vector3d::UnitY().cross(x);
    t1.normalize();
    const Eigen::Vector3d t2 = x.cross(t1);
    const double lambda = x.dot(g);  // multiplier of |x|² = 1
    const Eigen::Vector2d gr(t1.dot(g), t2.dot(g));
    const Eigen::Vector3d Ht1 = H * t1, Ht2 = H * t2;
    double a = t1.dot(Ht1), b = t1.dot(Ht2), c = t2.dot(Ht2);
    // Riemannian Hessian of the maximisation; the barrier part is negative semidefinite and the
    // curvature term −λI is negative whenever the vertex is pulled outward, so this is a Newton step.
    const double shift = std::max(lambda, 1e-3 * std::abs(a + c) + 1e-12);
    a -= shift;
    c -= shift;
    Eigen::Vector2d d2;
    if (!solve2(a, b, c, gr, d2)) break;
    d2 = -d2;
    const double slope = gr.dot(d2);
    if (!(slope > 1e-22)) break;
    Eigen::Vector3d step = t1 * d2.x() + t2 * d2.y();
    const double len = step.norm();
    if (len > 0.5) step *= 0.5 / len;
    double alpha = 1.0;
    bool accepted = false;
    Eigen::Vector3d y;
    double change = 0;
    for (int ls = 0; ls < 40; ++ls, alpha *= 0.5) {
      y = (x + alpha * step).normalized();
      change = localChange(x, y, p, n, eps, slack, count, mu, w);
      if (change >= 1e-4 * alpha * slope) {
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
    gained += change;
    x = y;
    for (int k = 0; k < count; ++k) slack[k] = n[k].dot(x) - eps[k];
    if (alpha * len < 1e-10) break;
  }
  return gained;
}

double barrierSweep(MatX3d& X, const VertexStars& stars, const std::vector<std::vector<int>>& colours,
                    const MatX3d& P, double mu, const Eigen::VectorXd& faceEps, double scale, int threads,
                    const Progress& progress, const Eigen::VectorXd* weights) {
  auto work = [&](const std::vector<int>& group, std::size_t begin, std::size_t end, double& gain) {
    std::vector<Eigen::Vector3d> n;
    std::vector<double> e, w;
    for (std::size_t i = begin; i < end; ++i) {
      const int v = group[i];
      const int k0 = stars.start[v], k1 = stars.start[v + 1];
      n.resize(k1 - k0);
      e.resize(k1 - k0);
      w.resize(k1 - k0);
      for (int k = k0; k < k1; ++k) {
        n[k - k0] = rowOf(X, stars.b[k]).cross(rowOf(X, stars.c[k]));
        e[k - k0] = std::max(kMinSafeDet, scale * faceEps[stars.face[k]]);
        if (weights) w[k - k0] = (*weights)[stars.face[k]];
      }
      Eigen::Vector3d x = rowOf(X, v);
      gain += improveVertex(x, rowOf(P, v), n.data(), e.data(), k1 - k0, mu, 2, weights ? w.data() : nullptr);
      X.row(v) = x.transpose();
    }
  };
  double total = 0.0;
  for (const auto& group : colours) {
    if (progress.cancelled()) break;
    const std::size_t m = group.size();
    if (threads <= 1 || m < 2000) {
      work(group, 0, m, total);
      continue;
    }
    const int nt = std::min<int>(threads, 8);
    std::vector<double> gains(nt, 0.0);
    // The vertices of one colour are independent: each chunk moves its own, whichever thread runs it.
    parallelFor(nt, nt, [&](int t, int) { work(group, m * t / nt, m * (t + 1) / nt, gains[t]); });
    for (double gv : gains) total += gv;
  }
  return total;
}

Eigen::VectorXd faceMargins(const MatX3d& V, const MatX3i& F, double eps, bool byArea) {
  const int nF = static_cast<int>(F.rows());
  Eigen::VectorXd e = Eigen::VectorXd::Constant(nF, eps);
  if (byArea && nF > 0) {
    const Eigen::VectorXd A = faceAreas(V, F);
    const double total = A.sum();
    // Not capped: a cap at 3ε left the large model faces (7 % of bull's) free to shrink to an
    // area ratio of 0.3·mean/area, and they were most of bull's bottom percentile.
    if (total > 0) e = eps * nF / total * A;
  }
  return e.cwiseMax(kMinSafeDet);
}

BarrierStats optimizeBarrier(MatX3d& X, const MatX3i& F, const MatX3d& P, const Eigen::VectorXd& faceEps,
                             const BarrierSettings& s, Progress& progress) {
  BarrierStats stats;
  const int nV = static_cast<int>(X.rows());
  const int nF = static_cast<int>(F.rows());
  const double h = std::sqrt(8.0 * M_PI / std::max(1, nF));
  const VertexStars stars = buildVertexStars(F, nV);
  const auto colours = colourVertices(stars, nV);
  double mu = s.muStart * h;
  const double muEnd = s.muEnd * h;
  // Phase one lives inside the barrier: a face below its margin gets the effective margin of half
  // its determinant, which only ever grows towards the margin; the others hold their margins.
  // t = min_f det_f / margin_f (capped at 1) measures how far this got.
  Eigen::VectorXd eff = Eigen::VectorXd::Zero(nF);
  double t = 0;
  // below: the faces under their margins after the last update.
  int below = nF;
  const int scaleThreads = nF > 20000 ? std::max(1, s.threads) : 1;
  auto updateScale = [&] {
    std::vector<double> ratios(scaleThreads, std::numeric_limits<double>::infinity());
    std::vector<int> counts(scaleThreads, 0);
    parallelFor(scaleThreads, scaleThreads, [&](int part, int) {
      const int f0 = static_cast<int>(static_cast<long long>(nF) * part / scaleThreads);
      const int f1 = static_cast<int>(static_cast<long long>(nF) * (part + 1) / scaleThreads);
      // (Local accumulators: through the vectors, every face's store to eff[] would have to be
      // read back before the next minimum, 15 % of bunny00@2's whole map in perf.)
      double ratio = std::numeric_limits<double>::infinity();
      int count = 0;
      for (int f = f0; f < f1; ++f) {
        const double d = tripleProduct(rowOf(X, F(f, 0)), rowOf(X, F(f, 1)), rowOf(X, F(f, 2)));
        const double margin = faceEps[f];
        const double e = d > margin ? margin : std::max(eff[f], 0.5 * d);
        eff[f] = e;
        ratio = std::min(ratio, d / margin);
        count += e < margin ? 1 : 0;
      }
      ratios[part] = ratio;
      counts[part] = count;
    });
    t = std::min(1.0, *std::min_element(ratios.begin(), ratios.end()));
    below = std::accumulate(counts.begin(), counts.end(), 0);
  };
  // Phase one: until every face holds its margin, raise the barrier weight whenever t stalls, so
  // that the barrier (which inflates the thinnest faces) wins over the pull of the objective.
  double muOne = mu;
  int stall = 0;
  double lastT = 0;
  while (stats.sweeps < s.phaseOneSweeps) {
    if (progress.cancelled()) {
      stats.cancelled = true;
      return stats;
    }
    updateScale();
    if (t >= 1) break;
    if (stats.sweeps >= s.phaseOneMinSweeps && below <= s.phaseOneBelowFraction * nF) break;
    if (stats.sweeps > 0 && t < 1.25 * lastT) {
      if (++stall >= 3) {
        muOne = std::min(muOne * 4, 100 * h);
        stall = 0;
      }
    } else {
      stall = 0;
    }
    lastT = t;
    barrierSweep(X, stars, colours, P, muOne, eff, 1.0, s.threads, progress);
    ++stats.sweeps;
    progress.report(std::min(0.99, static_cast<double>(stats.sweeps) / s.maxSweeps), "optimising the map");
  }
  if (s.newtonPhaseOneSteps > 0 && t < 1) {
    // Newton steps on the patch around the faces the sweeps left below their margins lift them;
    // kept only if CGAL's exact orientation test agrees that the result is fold-free (the line
    // search keeps det >= kMinSafeDet in doubles, so it always should).
    BarrierNewtonSettings ns;
    ns.mu = s.muStart * h;
    ns.maxSteps = s.newtonPhaseOneSteps;
    ns.stopAtMargins = true;
    ns.patchRings = s.newtonPatchRings;
    MatX3d before = X;
    const BarrierNewtonStats nst = barrierNewton(X, F, P, faceEps, ns, progress);
    if (nst.cancelled) {
      stats.cancelled = true;
      return stats;
    }
    stats.newtonSteps = nst.steps;
    if (!certifySphereMap(X, F).valid()) {
      X = std::move(before);
      stats.newtonSteps = 0;
    }
  }
  // Faces still below their margins keep a growing barrier weight through the continuation (as
  // in phase one's Newton steps), so that the objective cannot keep them compressed.
  Eigen::VectorXd weight = Eigen::VectorXd::Ones(nF);
  const double wGrow = s.belowWeightGrowth;
  auto growWeights = [&] {
    for (int f = 0; f < nF; ++f)
      weight[f] = eff[f] < faceEps[f] ? std::min(weight[f] * wGrow, s.belowWeightMax) : 1.0;
  };
  // Barrier continuation at full margins.
  const int stagesPlanned = 1 + static_cast<int>(std::ceil(std::log(s.muStart / s.muEnd) / std::log(1.0 / s.muFactor)));
  const int budget = stats.sweeps + s.maxSweeps;
  for (int stage = 0; stage < stagesPlanned && stats.sweeps < budget; ++stage) {
    ++stats.stages;
    for (int k = 0; k < s.sweepsPerStage && stats.sweeps < budget; ++k) {
      if (progress.cancelled()) {
        stats.cancelled = true;
        return stats;
      }
      updateScale();
      if (wGrow > 1) growWeights();
      const double gain = barrierSweep(X, stars, colours, P, mu, eff, 1.0, s.threads, progress, wGrow > 1 ? &weight : nullptr);
      ++stats.sweeps;
      progress.report(std::min(0.99, static_cast<double>(stats.sweeps) / budget), "optimising the map");
      if (gain < s.tolerance * nV) break;
    }
    mu = std::max(muEnd, mu * s.muFactor);
  }
  if (progress.cancelled()) {  // a cancel during the last sweep, which it cut short
    stats.cancelled = true;
    return stats;
  }
  updateScale();
  stats.marginReached = t;
  stats.objective = sphereObjective(X, P);
  return stats;
}

} // namespace spheremorph::core
