#include "core/sphere/global_newton.h"

#include "core/common/parallel_for.h"
#include "core/common/supernodal_cholesky.h"
#include "core/sphere/sphere_geometry.h"

#include <Eigen/Sparse>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

namespace spheremorph::core {

namespace {

// The barrier objective over the moving vertices and the faces they touch (the rest is constant),
// or −∞ when one of those faces is at or below its margin.
double barrierValue(const MatX3d& X, const MatX3i& F, const MatX3d& P, double mu, const Eigen::VectorXd& margin,
                    const Eigen::VectorXd& weight, const std::vector<int>& vertices, const std::vector<int>& faces) {
  double v = 0;
  for (int i : vertices) v += P.row(i).dot(X.row(i));
  for (int f : faces) {
    const double det = tripleProduct(rowOf(X, F(f, 0)), rowOf(X, F(f, 1)), rowOf(X, F(f, 2)));
    const double s = det - margin[f];
    if (!(s > 0) || !(det >= kMinSafeDet)) return -std::numeric_limits<double>::infinity();
    v += mu * weight[f] * std::log(s);
  }
  return v;
}

// [v]×: the matrix of w ↦ v × w.
Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// The 2n x 2n pattern of the tangent Hessian over the n moving vertices (local index local[v],
// −1 for a fixed vertex): 2 x 2 blocks on the diagonal and on every edge between moving vertices,
// with, for each active face and ordered vertex pair (a, b), the storage offsets of the block's two
// columns (rows 2a and 2a+1 are adjacent in a compressed column; −1 where a or b is fixed).
struct HessianPattern {
  Eigen::SparseMatrix<double> A;
  std::vector<std::array<int, 18>> faceOffsets;  // per active face: (column 2b, column 2b+1) for the 9 pairs
  std::vector<std::array<int, 2>> diagonal;      // per moving vertex: offsets of (2v, 2v) and (2v+1, 2v+1)
};

// The moving neighbours of every moving vertex over the active faces, itself included, sorted:
// the block rows of its two columns (start: #n + 1 offsets into index).
struct BlockNeighbours {
  std::vector<int> start, index;
  // Position of moving vertex i among j's neighbours.
  [[nodiscard]] int position(int j, int i) const {
    return static_cast<int>(std::lower_bound(index.begin() + start[j], index.begin() + start[j + 1], i) - index.begin()) - start[j];
  }
};

BlockNeighbours blockNeighbours(const MatX3i& F, const std::vector<int>& faces, const std::vector<int>& local, int n) {
  std::vector<int> count(n + 1, 0);
  auto pairs = [&](auto&& visit) {
    for (int v = 0; v < n; ++v) visit(v, v);
    for (int f : faces)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          if (a != b && local[F(f, a)] >= 0 && local[F(f, b)] >= 0) visit(local[F(f, b)], local[F(f, a)]);
  };
  pairs([&](int j, int) { ++count[j + 1]; });
  for (int j = 0; j < n; ++j) count[j + 1] += count[j];
  std::vector<int> all(count[n]), fill(count.begin(), count.end() - 1);
  pairs([&](int j, int i) { all[fill[j]++] = i; });
  BlockNeighbours nb;
  nb.start.assign(n + 1, 0);
  nb.index.reserve(all.size() / 2);
  for (int j = 0; j < n; ++j) {
    std::sort(all.begin() + count[j], all.begin() + count[j + 1]);
    const auto end = std::unique(all.begin() + count[j], all.begin() + count[j + 1]);
    nb.index.insert(nb.index.end(), all.begin() + count[j], end);
    nb.start[j + 1] = static_cast<int>(nb.index.size());
  }
  return nb;
}

// The pattern written directly in compressed columns (column 2j + c holds rows 2i and 2i + 1 for
// every neighbour i of j), each offset found in j's short neighbour list: assembling the same
// pattern from triplets and looking the offsets up took 0.77 s on man refined to 560k faces.
HessianPattern buildPattern(const MatX3i& F, const std::vector<int>& faces, const std::vector<int>& local, int n) {
  HessianPattern h;
  const BlockNeighbours nb = blockNeighbours(F, faces, local, n);
  h.A.resize(2 * n, 2 * n);
  h.A.resizeNonZeros(static_cast<Eigen::Index>(4 * nb.index.size()));
  int* outer = h.A.outerIndexPtr();
  int* inner = h.A.innerIndexPtr();
  outer[0] = 0;
  for (int j = 0; j < n; ++j) {
    const int size = 2 * (nb.start[j + 1] - nb.start[j]);
    for (int c = 0; c < 2; ++c) {
      int* rows = inner + outer[2 * j + c];
      for (int k = nb.start[j]; k < nb.start[j + 1]; ++k) {
        *rows++ = 2 * nb.index[k];
        *rows++ = 2 * nb.index[k] + 1;
      }
      outer[2 * j + c + 1] = outer[2 * j + c] + size;
    }
  }
  std::fill(h.A.valuePtr(), h.A.valuePtr() + h.A.nonZeros(), 0.0);
  // Offset of entry (2i, 2j + c).
  auto offset = [&](int i, int j, int c) { return outer[2 * j + c] + 2 * nb.position(j, i); };
  h.faceOffsets.resize(faces.size());
  for (std::size_t fi = 0; fi < faces.size(); ++fi)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const int la = local[F(faces[fi], a)], lb = local[F(faces[fi], b)];
        const bool both = la >= 0 && lb >= 0;
        h.faceOffsets[fi][2 * (3 * a + b)] = both ? offset(la, lb, 0) : -1;
        h.faceOffsets[fi][2 * (3 * a + b) + 1] = both ? offset(la, lb, 1) : -1;
      }
  h.diagonal.resize(n);
  for (int v = 0; v < n; ++v) h.diagonal[v] = {offset(v, v, 0), offset(v, v, 1) + 1};
  return h;
}

// The vertices within `rings` rings of the faces below their margins (all vertices when rings < 0).
std::vector<int> movingVertices(const MatX3d& X, const MatX3i& F, const Eigen::VectorXd& margin, int rings) {
  const int nV = static_cast<int>(X.rows()), nF = static_cast<int>(F.rows());
  std::vector<int> out;
  if (rings < 0) {
    out.resize(nV);
    for (int v = 0; v < nV; ++v) out[v] = v;
    return out;
  }
  std::vector<char> in(nV, 0);
  for (int f = 0; f < nF; ++f)
    if (tripleProduct(rowOf(X, F(f, 0)), rowOf(X, F(f, 1)), rowOf(X, F(f, 2))) <= margin[f])
      for (int k = 0; k < 3; ++k) in[F(f, k)] = 1;
  for (int r = 0; r < rings; ++r) {
    std::vector<char> next = in;
    for (int f = 0; f < nF; ++f)
      if (in[F(f, 0)] || in[F(f, 1)] || in[F(f, 2)])
        for (int k = 0; k < 3; ++k) next[F(f, k)] = 1;
    in.swap(next);
  }
  for (int v = 0; v < nV; ++v)
    if (in[v]) out.push_back(v);
  return out;
}

} // namespace

BarrierNewtonStats barrierNewton(MatX3d& X, const MatX3i& F, const MatX3d& P, const Eigen::VectorXd& margin,
                                 const BarrierNewtonSettings& settings, const Progress& progress) {
  BarrierNewtonStats stats;
  // Polled between the parts of the set-up and of each step, so that a cancel waits for one part.
  auto stop = [&] { return stats.cancelled = stats.cancelled || progress.cancelled(); };
  const auto t0 = std::chrono::steady_clock::now();
  const int nV = static_cast<int>(X.rows()), nF = static_cast<int>(F.rows());
  const double mu = settings.mu;
  // Working margins: the requested margin where it holds, half the determinant where it does not
  // (with a barrier weight that grows until the face reaches its margin).
  Eigen::VectorXd eff(nF), weight = Eigen::VectorXd::Ones(nF);
  auto detOf = [&](int f) { return tripleProduct(rowOf(X, F(f, 0)), rowOf(X, F(f, 1)), rowOf(X, F(f, 2))); };
  for (int f = 0; f < nF; ++f) {
    const double d = detOf(f);
    if (!(d >= kMinSafeDet)) return stats;  // not a fold-free start: leave X alone
    eff[f] = d > margin[f] ? margin[f] : std::max(0.5 * kMinSafeDet, 0.5 * d);
  }
  // The moving vertices (local indices), and the active faces: those with a moving vertex.
  const std::vector<int> moving = movingVertices(X, F, margin, settings.patchRings);
  const int n = static_cast<int>(moving.size());
  stats.movingVertices = n;
  if (n == 0 || stop()) return stats;  // n = 0: every face already holds its margin, nothing to solve
  std::vector<int> local(nV, -1), faces;
  for (int i = 0; i < n; ++i) local[moving[i]] = i;
  for (int f = 0; f < nF; ++f)
    if (local[F(f, 0)] >= 0 || local[F(f, 1)] >= 0 || local[F(f, 2)] >= 0) faces.push_back(f);
  if (stop()) return stats;
  HessianPattern pat = buildPattern(F, faces, local, n);
  if (stop()) return stats;
  const std::size_t nnz = static_cast<std::size_t>(pat.A.nonZeros());
  std::vector<double> values(nnz);
  // (Our supernodal factorisation: Eigen's SimplicialLDLT took most of each step on man refined
  // to 560k faces, whose patch is large.)
  SupernodalCholesky solver;
  if (!solver.analyzePattern(pat.A, progress)) {
    stats.cancelled = true;
    return stats;
  }
  const int threads = parallelThreads(2);
  std::vector<Eigen::Matrix<double, 3, 2>> T(n);
  Eigen::VectorXd g(2 * n), lambda(n), trace(n);
  MatX3d Y = X, step(n, 3);
  auto below = [&] {
    int c = 0;
    for (int f : faces) c += eff[f] < margin[f] ? 1 : 0;
    return c;
  };
  double rho = -1;
  for (int it = 0; it < settings.maxSteps && n > 0; ++it) {
    if (stop()) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > settings.maxSeconds) break;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d x = rowOf(X, moving[i]);
      Eigen::Vector3d t1 = std::abs(x.x()) < 0.9 ? Eigen::Vector3d::UnitX().cross(x) : Eigen::Vector3d::UnitY().cross(x);
      t1.normalize();
      T[i].col(0) = t1;
      T[i].col(1) = x.cross(t1);
      g.segment<2>(2 * i) = T[i].transpose() * rowOf(P, moving[i]);
      lambda[i] = P.row(moving[i]).dot(X.row(moving[i]));  // x·P: the objective's curvature term on the sphere
      trace[i] = 0;
    }
    std::fill(values.begin(), values.end(), 0.0);
    for (std::size_t fi = 0; fi < faces.size(); ++fi) {
      const int f = faces[fi];
      const int id[3] = {F(f, 0), F(f, 1), F(f, 2)};
      const int li[3] = {local[id[0]], local[id[1]], local[id[2]]};
      const Eigen::Vector3d p[3] = {rowOf(X, id[0]), rowOf(X, id[1]), rowOf(X, id[2])};
      const double det = tripleProduct(p[0], p[1], p[2]);
      const double s = det - eff[f];
      const double muf = mu * weight[f];
      // A fixed vertex gets a zero tangent basis: its rows and columns of the block vanish.
      Eigen::Matrix<double, 3, 2> Tk[3];
      for (int k = 0; k < 3; ++k) Tk[k] = li[k] >= 0 ? T[li[k]] : Eigen::Matrix<double, 3, 2>::Zero();
      Eigen::Matrix<double, 6, 1> J;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d dk = p[(k + 1) % 3].cross(p[(k + 2) % 3]);  // ∂det/∂p_k
        J.segment<2>(2 * k) = Tk[k].transpose() * dk;
        if (li[k] >= 0) g.segment<2>(2 * li[k]) += (muf / s) * J.segment<2>(2 * k);
      }
      // The face's term of −Hess(mu·log s) in its six tangent coordinates: mu ∇s∇sᵀ/s² − mu ∇²s/s
      // (∇²det has zero diagonal blocks and ∂²det/∂p_a∂p_b = −[p_c]× for (a, b, c) in cyclic
      // order) plus the sphere's curvature, mu (x_k·∂det/∂p_k)/s = mu det/s on each vertex. Log
      // det is not concave (det is trilinear), so the block is made positive semidefinite by
      // clamping its eigenvalues, which keeps the step an ascent direction.
      Eigen::Matrix<double, 6, 6> H = (muf / (s * s)) * J * J.transpose();
      for (int k = 0; k < 3; ++k)
        if (li[k] >= 0) H.block<2, 2>(2 * k, 2 * k).diagonal().array() += muf * det / s;
      for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        const Eigen::Matrix2d K = (muf / s) * (Tk[a].transpose() * crossMatrix(p[c]) * Tk[b]);
        H.block<2, 2>(2 * a, 2 * b) += K;
        H.block<2, 2>(2 * b, 2 * a) += K.transpose();
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(H);
      if (eig.eigenvalues().minCoeff() < 0)
        H = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() * eig.eigenvectors().transpose();
      const auto& off = pat.faceOffsets[fi];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          const int o0 = off[2 * (3 * a + b)], o1 = off[2 * (3 * a + b) + 1];
          if (o0 < 0) continue;
          values[o0] += H(2 * a, 2 * b);
          values[o0 + 1] += H(2 * a + 1, 2 * b);
          values[o1] += H(2 * a, 2 * b + 1);
          values[o1 + 1] += H(2 * a + 1, 2 * b + 1);
        }
      for (int k = 0; k < 3; ++k)
        if (li[k] >= 0) trace[li[k]] += H.block<2, 2>(2 * k, 2 * k).trace();
    }
    // The objective's curvature term (P·x)·I, kept positive, and the damping rho·I.
    if (rho < 0) rho = 0.5 * trace.mean() * settings.initialDamping;
    for (int i = 0; i < n; ++i) {
      const double shift = std::max(lambda[i], 0.0) + rho + 1e-9 * trace[i] + 1e-14;
      values[pat.diagonal[i][0]] += shift;
      values[pat.diagonal[i][1]] += shift;
    }
    std::copy(values.begin(), values.end(), pat.A.valuePtr());
    if (stop() || !solver.factorize(pat.A, threads) || stop()) break;
    const Eigen::VectorXd d = solver.solve(g);
    if (!d.allFinite()) break;
    const double slope = g.dot(d);
    if (!(slope > 0)) break;
    if (below() == 0 && (settings.stopAtMargins || 0.5 * slope < settings.tolerance * n)) {
      stats.converged = true;
      break;
    }
    double longest = 0;
    for (int i = 0; i < n; ++i) {
      step.row(i) = (T[i] * d.segment<2>(2 * i)).transpose();
      longest = std::max(longest, step.row(i).norm());
    }
    const double f0 = barrierValue(X, F, P, mu, eff, weight, moving, faces);
    double alpha = longest > settings.maxStep ? settings.maxStep / longest : 1.0;
    bool accepted = false;
    int halvings = 0;
    for (; halvings < 40 && !accepted; ++halvings) {
      for (int i = 0; i < n; ++i) Y.row(moving[i]) = (X.row(moving[i]) + alpha * step.row(i)).normalized();
      const double fy = barrierValue(Y, F, P, mu, eff, weight, moving, faces);
      accepted = fy >= f0 + 1e-4 * alpha * slope;
      if (!accepted) alpha *= 0.5;
    }
    if (!accepted) {
      for (int v : moving) Y.row(v) = X.row(v);
      break;
    }
    // Levenberg–Marquardt damping: a step the line search had to shorten (or the step cap) asks
    // for more damping, a full one for less, so weakly held vertices stop proposing long moves.
    rho *= halvings <= 1 ? 0.3 : halvings == 2 ? 1.0 : 4.0;
    for (int v : moving) X.row(v) = Y.row(v);
    ++stats.steps;
    // Faces still below their margins: their barrier weight doubles, so that its push grows where
    // the objective compresses them; a face that reaches its margin switches to it (weight 1).
    for (int f : faces)
      if (eff[f] < margin[f]) {
        if (detOf(f) > margin[f]) {
          eff[f] = margin[f];
          weight[f] = 1;
        } else {
          weight[f] = std::min(weight[f] * 2, settings.maxWeight);
        }
      }
  }
  double ratio = std::numeric_limits<double>::infinity();
  for (int f = 0; f < nF; ++f) ratio = std::min(ratio, detOf(f) / margin[f]);
  stats.marginReached = std::min(1.0, ratio);
  return stats;
}

} // namespace spheremorph::core
