#include "core/morph/morph_path.h"

#include "core/common/parallel_for.h"
#include "core/common/supernodal_cholesky.h"
#include "core/mesh/connectivity.h"
#include "core/mesh/mesh.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <queue>

namespace spheremorph::core {

// The factorised normal equations of the edge least-squares problem, with vertex 0 pinned.
struct MorphPath::Solver {
  SupernodalCholesky chol;  // of the n - 1 unknowns (vertex i + 1 is unknown i)
};

namespace {

constexpr double kPi = 3.14159265358979323846;

// The rotation exp(ω) (Rodrigues' formula).
Eigen::Matrix3d rotationOf(const Eigen::Vector3d& omega) {
  const double angle = omega.norm();
  if (angle < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix();
}

// 4√3·area / Σ|e|² of the triangle with edge vectors e0, e1, e2 (1 equilateral, 0 degenerate).
double shapeQuality(const Eigen::Vector3d& e0, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2) {
  const double sum = e0.squaredNorm() + e1.squaredNorm() + e2.squaredNorm();
  return sum > 0 ? 2.0 * std::sqrt(3.0) * e0.cross(e1).norm() / sum : 0.0;
}

// The polar decomposition J = R·V·diag(s)·Vᵀ of the affine map taking triangle (a0, a1) (edge
// vectors) with its unit normal onto (b0, b1) with its own.
struct Polar {
  Eigen::Quaterniond rotation;
  Eigen::Matrix3d frame;  // V
  Eigen::Vector3d scale;  // s
};

Polar polarDecomposition(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b0,
                         const Eigen::Vector3d& b1) {
  Eigen::Matrix3d MA, MB;
  MA << a0, a1, a0.cross(a1).normalized();
  MB << b0, b1, b0.cross(b1).normalized();
  const Eigen::Matrix3d J = MB * MA.inverse();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // Both triangles are non-degenerate and J maps n_A onto n_B, so det J > 0 and U·Vᵀ is a rotation.
  return {Eigen::Quaterniond(Eigen::Matrix3d(svd.matrixU() * svd.matrixV().transpose())), svd.matrixV(),
          svd.singularValues()};
}

// The mean face area of the merged mesh on A and on B.
struct MeanAreas {
  double a = 0, b = 0;
};

MeanAreas meanAreas(const MergedMesh& m) { return {faceAreas(m.VA, m.F).mean(), faceAreas(m.VB, m.F).mean()}; }

// Per-face polar decompositions; faces degenerate or tiny at either end (or whose decomposition is
// not a rotation and a positive stretch) have none. Stops early, with a partial result, on a cancel.
struct FacePolars {
  std::vector<Polar> polar;  // #M
  std::vector<char> own;     // #M: the face has a decomposition of its own
  Eigen::VectorXd area;      // #M: area on A
};

FacePolars facePolars(const MergedMesh& m, const MeanAreas& mean, double minQuality, int threads, Progress& progress) {
  const int nf = m.faceCount();
  FacePolars r;
  r.polar.resize(static_cast<std::size_t>(nf));
  r.own.assign(static_cast<std::size_t>(nf), 0);
  r.area = Eigen::VectorXd::Zero(nf);
  // A face turns by its own rotation when its area is at least 1e-4 of the mean at both ends (its
  // edges at least about a hundredth of a typical edge): the maps' rounding, the ends' small
  // differences and the overlay's relaxation move the corners of tinier faces by as much as their
  // size, which turns them every which way (a self-morph with a relaxed overlay folded 3 % of its
  // faces when they did).
  const double minA = 1e-4 * mean.a, minB = 1e-4 * mean.b;
  const int chunk = 4096, chunks = (nf + chunk - 1) / chunk;
  parallelFor(chunks, threads, [&](int c, int) {
    if (progress.cancelled()) return;  // the caller polls again and discards the result
    for (int f = c * chunk; f < std::min(nf, (c + 1) * chunk); ++f) {
      const Eigen::Vector3d a0 = m.VA.row(m.F(f, 1)) - m.VA.row(m.F(f, 0)), a1 = m.VA.row(m.F(f, 2)) - m.VA.row(m.F(f, 0));
      const Eigen::Vector3d b0 = m.VB.row(m.F(f, 1)) - m.VB.row(m.F(f, 0)), b1 = m.VB.row(m.F(f, 2)) - m.VB.row(m.F(f, 0));
      r.area(f) = 0.5 * a0.cross(a1).norm();
      if (!(shapeQuality(a0, a1, a1 - a0) >= minQuality && shapeQuality(b0, b1, b1 - b0) >= minQuality)) continue;
      const Polar p = polarDecomposition(a0, a1, b0, b1);
      const double det = p.rotation.toRotationMatrix().determinant();
      if (!(std::abs(det - 1.0) < 1e-6 && p.scale.minCoeff() > 0 && p.scale.allFinite())) continue;
      if (!(r.area(f) >= minA && 0.5 * b0.cross(b1).norm() >= minB)) continue;
      r.polar[static_cast<std::size_t>(f)] = p;
      r.own[static_cast<std::size_t>(f)] = 1;
    }
  });
  return r;
}

// The rotation of the best rigid fit of VA onto VB (Kabsch, vertices weighted equally).
Eigen::Quaterniond globalRotation(const MatX3d& VA, const MatX3d& VB) {
  const MatX3d a = VA.rowwise() - VA.colwise().mean(), b = VB.rowwise() - VB.colwise().mean();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(a.transpose() * b, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1;
  return Eigen::Quaterniond(Eigen::Matrix3d(svd.matrixV() * D * svd.matrixU().transpose()));
}

// The rotation vector θ·axis of unit quaternion q, with θ in [0, 2π]: q and −q are the same
// rotation taken the short and the long way round.
Eigen::Vector3d rotationVector(const Eigen::Quaterniond& q) {
  const double s = q.vec().norm();
  return s > 1e-300 ? Eigen::Vector3d(2.0 * std::atan2(s, q.w()) / s * q.vec()) : Eigen::Vector3d::Zero();
}

// Lifts the face rotations to quaternions whose signs agree between neighbours: grown in Prim's
// order on the face graph (the closest rotations first, faces with a rotation of their own before
// the others) from the largest face nearest the global rotation q0, whose sign is q0's. Each face
// takes the sign nearest the last face with a rotation of its own on its way (its guide); a face
// without one takes its guide's. Returns the rotation vectors (#M x 3).
MatX3d liftRotations(const FacePolars& r, const Connectivity& conn, const Eigen::Quaterniond& q0) {
  const int nf = static_cast<int>(r.polar.size());
  MatX3d out = MatX3d::Zero(nf, 3);
  if (nf == 0) return out;
  std::vector<Eigen::Quaterniond> q(static_cast<std::size_t>(nf), q0), guide(static_cast<std::size_t>(nf), q0);
  int seed = 0;
  double best = -1;
  for (int f = 0; f < nf; ++f) {
    const auto fi = static_cast<std::size_t>(f);
    if (!r.own[fi]) continue;
    q[fi] = r.polar[fi].rotation;
    const double score = r.area(f) * std::abs(q[fi].dot(q0));
    if (score > best) best = score, seed = f;
  }
  struct Item {
    double cost;
    int face, from;
    bool operator<(const Item& o) const { return cost > o.cost; }  // min-heap
  };
  std::vector<char> done(static_cast<std::size_t>(nf), 0);
  std::priority_queue<Item> queue;
  queue.push({0.0, seed, -1});
  while (!queue.empty()) {
    const Item it = queue.top();
    queue.pop();
    const auto fi = static_cast<std::size_t>(it.face);
    if (done[fi]) continue;
    done[fi] = 1;
    const Eigen::Quaterniond& way = it.from < 0 ? q0 : guide[static_cast<std::size_t>(it.from)];
    if (!r.own[fi]) q[fi] = way;
    else if (q[fi].dot(way) < 0) q[fi].coeffs() *= -1.0;
    guide[fi] = r.own[fi] ? q[fi] : way;
    for (int k = 0; k < 3; ++k) {
      const int g = Connectivity::face(conn.twin[static_cast<std::size_t>(3 * it.face + k)]);
      const auto gi = static_cast<std::size_t>(g);
      if (done[gi]) continue;
      const double turn = r.own[gi] ? 1.0 - std::abs(q[gi].dot(guide[fi])) : 1.0;
      queue.push({(r.own[gi] ? 0.0 : 2.0) + turn, g, it.face});
    }
  }
  for (int f = 0; f < nf; ++f) out.row(f) = rotationVector(q[static_cast<std::size_t>(f)]).transpose();
  return out;
}

// Weight of every half-edge: (ℓ_ref / max(ℓ, floor·ℓ_ref))², ℓ the mean of its lengths on A and
// on B, ℓ_ref the edge of an equilateral triangle of the mean face area (the two ends averaged).
// Twin half-edges get the same weight; the weights span at most 1/floor² over the edges up to
// ℓ_ref, whatever the overlay's slivers (a model merged with itself makes mostly tiny faces).
Eigen::VectorXd edgeWeights(const MergedMesh& m, const MeanAreas& mean, double floor) {
  const Eigen::Index nh = 3 * m.F.rows();
  const double meanArea = 0.5 * (mean.a + mean.b);
  const double reference = std::sqrt(4.0 * meanArea / std::sqrt(3.0));
  Eigen::VectorXd w = Eigen::VectorXd::Ones(nh);
  if (!(reference > 0)) return w;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = m.F(f, k), j = m.F(f, (k + 1) % 3);
      const double length = 0.5 * ((m.VA.row(j) - m.VA.row(i)).norm() + (m.VB.row(j) - m.VB.row(i)).norm());
      const double ratio = reference / std::max(length, floor * reference);
      w(3 * f + k) = ratio * ratio;
    }
  return w;
}

// Lower triangle of the normal equations Σ_h w_h (x_to − x_from − g_h)² over the half-edges, with
// vertex 0 pinned (unknown i is vertex i + 1). Written straight into compressed columns from the
// undirected edges (triplets took 144 bytes per face and a sorted copy on top).
SupernodalCholesky::SpMat pinnedLaplacian(const Connectivity& conn, const Eigen::VectorXd& w, int n) {
  const int m = n - 1;
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(m);
  for (int h = 0; h < static_cast<int>(conn.twin.size()); ++h) {
    const int i = conn.from(h) - 1, j = conn.to(h) - 1;
    if (i >= 0) diagonal(i) += w(h);
    if (j >= 0) diagonal(j) += w(h);
  }
  // Column c holds its diagonal, then the unknowns above c joined to it by an edge, in order.
  std::vector<int> start(static_cast<std::size_t>(m) + 1, 0);
  for (int e = 0; e < conn.edgeCount(); ++e) {
    const int h = conn.edgeHalfEdge[static_cast<std::size_t>(e)];
    const int i = conn.from(h) - 1, j = conn.to(h) - 1;
    if (i >= 0 && j >= 0) ++start[static_cast<std::size_t>(std::min(i, j)) + 1];
  }
  for (int c = 0; c < m; ++c) start[static_cast<std::size_t>(c) + 1] += start[static_cast<std::size_t>(c)] + 1;
  SupernodalCholesky::SpMat L(m, m);
  L.resizeNonZeros(start.back());
  std::vector<int> fill(start.begin(), start.end() - 1);
  auto put = [&](int column, int row, double value) {
    const int k = fill[static_cast<std::size_t>(column)]++;
    L.innerIndexPtr()[k] = row;
    L.valuePtr()[k] = value;
  };
  for (int c = 0; c < m; ++c) put(c, c, diagonal(c));
  for (int e = 0; e < conn.edgeCount(); ++e) {
    const int h = conn.edgeHalfEdge[static_cast<std::size_t>(e)];
    const int i = conn.from(h) - 1, j = conn.to(h) - 1;
    const int twin = conn.twin[static_cast<std::size_t>(h)];
    if (i >= 0 && j >= 0) put(std::min(i, j), std::max(i, j), -(w(h) + (twin >= 0 ? w(twin) : 0.0)));
  }
  // Sort each column's rows; two edges between the same vertices (none in a valid merged mesh)
  // would be summed into one entry.
  std::vector<std::pair<int, double>> column;
  int out = 0;
  for (int c = 0; c < m; ++c) {
    const int b = start[static_cast<std::size_t>(c)], e = start[static_cast<std::size_t>(c) + 1];
    column.clear();
    for (int k = b; k < e; ++k) column.emplace_back(L.innerIndexPtr()[k], L.valuePtr()[k]);
    std::sort(column.begin() + 1, column.end());
    L.outerIndexPtr()[c] = out;
    for (std::size_t k = 0; k < column.size(); ++k) {
      if (k > 1 && column[k].first == column[k - 1].first) {
        L.valuePtr()[out - 1] += column[k].second;
        continue;
      }
      L.innerIndexPtr()[out] = column[k].first;
      L.valuePtr()[out++] = column[k].second;
    }
  }
  L.outerIndexPtr()[m] = out;
  L.data().resize(out);
  return L;
}

// What a face aims at, apart from its rotation: its stretch, or for a face degenerate at an end
// its B edges rotated back.
struct FaceStretches {
  std::vector<Eigen::Quaterniond> frame;  // #M: V as a rotation (identity for a degenerate face)
  MatX3d scale;                           // #M x 3: s (ones for a degenerate face)
  std::vector<int> degenerateSlot;        // #M: row block in degenerateEdgeB, or -1
  MatX3d degenerateEdgeB;                 // 3 rows per degenerate face
};

FaceStretches faceStretches(const MergedMesh& m, const FacePolars& polars, const MatX3d& rotationLog) {
  const int nf = m.faceCount();
  FaceStretches r;
  r.frame.assign(static_cast<std::size_t>(nf), Eigen::Quaterniond::Identity());
  r.scale = MatX3d::Ones(nf, 3);
  r.degenerateSlot.assign(static_cast<std::size_t>(nf), -1);
  int degenerate = 0;
  for (int f = 0; f < nf; ++f) {
    const auto fi = static_cast<std::size_t>(f);
    if (!polars.own[fi]) {
      r.degenerateSlot[fi] = degenerate++;
      continue;
    }
    // V·diag(s)·Vᵀ does not change when a column of V changes sign: V is kept as a rotation.
    Eigen::Matrix3d V = polars.polar[fi].frame;
    if (V.determinant() < 0) V.col(2) *= -1.0;
    r.frame[fi] = Eigen::Quaterniond(V);
    r.scale.row(f) = polars.polar[fi].scale.transpose();
  }
  r.degenerateEdgeB.resize(3 * degenerate, 3);
  for (int f = 0; f < nf; ++f) {
    const int slot = r.degenerateSlot[static_cast<std::size_t>(f)];
    if (slot < 0) continue;
    const Eigen::Matrix3d Rt = rotationOf(rotationLog.row(f).transpose()).transpose();
    for (int k = 0; k < 3; ++k)
      r.degenerateEdgeB.row(3 * slot + k) = (Rt * (m.VB.row(m.F(f, (k + 1) % 3)) - m.VB.row(m.F(f, k))).transpose()).transpose();
  }
  return r;
}

// The mean rotation vector of each vertex's faces (#Mv x 3), which carries the normals.
MatX3d vertexRotations(const MatX3i& F, const MatX3d& rotationLog, int n) {
  MatX3d out = MatX3d::Zero(n, 3);
  Eigen::VectorXd count = Eigen::VectorXd::Zero(n);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      out.row(F(f, k)) += rotationLog.row(f);
      count(F(f, k)) += 1.0;
    }
  for (int v = 0; v < n; ++v)
    if (count(v) > 0) out.row(v) /= count(v);
  return out;
}

// λ_max / λ_min of the factorised SPD matrix (lower triangle `L`) from a few power and inverse
// power iterations: an estimate from below, enough to tell a well-posed system from a broken one.
double estimateCondition(const SupernodalCholesky::SpMat& L, const SupernodalCholesky& chol) {
  const Eigen::Index n = L.rows();
  if (n == 0) return 1.0;
  const auto full = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    return L.selfadjointView<Eigen::Lower>() * x;
  };
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0), y = x;
  double lmax = 0, lminInv = 0;
  for (int i = 0; i < 12; ++i) {
    x /= x.norm();
    const Eigen::VectorXd ax = full(x);
    lmax = x.dot(ax);
    x = ax;
    y /= y.norm();
    const Eigen::VectorXd ay = chol.solve(y);
    lminInv = y.dot(ay);
    y = ay;
  }
  return lmax * lminInv;
}

void checkT(double t) {
  if (!(t >= 0.0 && t <= 1.0)) throw Error(Status::BadInput, "the morph parameter t must lie in [0, 1], got " + std::to_string(t));
}

} // namespace

void MorphPath::faceTargets(Eigen::Index f, double t, Eigen::Ref<MatX3d> out) const {
  Eigen::Vector3d edgeA[3];
  for (int k = 0; k < 3; ++k) edgeA[k] = (VA_.row(F_(f, (k + 1) % 3)) - VA_.row(F_(f, k))).transpose();
  const Eigen::Matrix3d R = rotationOf(t * rotationLog_.row(f).transpose());
  const int slot = degenerateSlot_[static_cast<std::size_t>(f)];
  if (slot >= 0) {
    for (int k = 0; k < 3; ++k)
      out.row(k) = (R * ((1.0 - t) * edgeA[k] + t * degenerateEdgeB_.row(3 * slot + k).transpose())).transpose();
    return;
  }
  const Eigen::Matrix3d V = stretchFrame_[static_cast<std::size_t>(f)].toRotationMatrix();
  // The stretch goes geometrically, s^t: on the real pairs of the benchmark (distortion means
  // 3–6) the linear (1 − t) + t·s swelled the in-betweens by up to 27 % in volume.
  const Eigen::Vector3d s = stretchScale_.row(f).transpose().array().pow(t);
  const Eigen::Matrix3d M = R * V * s.asDiagonal() * V.transpose();
  for (int k = 0; k < 3; ++k) out.row(k) = (M * edgeA[k]).transpose();
}

MatX3d MorphPath::solve(double t) const {
  const Eigen::Index nf = F_.rows();
  // The faces' target edges, a block of faces at a time (computed in parallel, then added to the
  // right-hand side in face order, so the sums do not depend on the threads).
  constexpr Eigen::Index kBlock = 1 << 16;
  MatX3d target(3 * std::min(nf, kBlock), 3);
  MatX3d rhs = MatX3d::Zero(n_ - 1, 3);
  for (Eigen::Index first = 0; first < nf; first += kBlock) {
    const Eigen::Index count = std::min(kBlock, nf - first);
    const int chunk = 8192, chunks = static_cast<int>((count + chunk - 1) / chunk);
    parallelFor(chunks, threads_, [&](int c, int) {
      for (Eigen::Index b = static_cast<Eigen::Index>(c) * chunk; b < std::min<Eigen::Index>(count, (c + 1) * chunk); ++b)
        faceTargets(first + b, t, target.middleRows<3>(3 * b));
    });
    for (Eigen::Index b = 0; b < count; ++b)
      for (int k = 0; k < 3; ++k) {
        const Eigen::Index f = first + b;
        const int i = F_(f, k) - 1, j = F_(f, (k + 1) % 3) - 1;
        const Eigen::RowVector3d g = weight_(3 * f + k) * target.row(3 * b + k);
        if (j >= 0) rhs.row(j) += g;
        if (i >= 0) rhs.row(i) -= g;
      }
  }
  MatX3d X = MatX3d::Zero(n_, 3);
  parallelFor(3, std::min(3, threads_), [&](int c, int) {
    X.col(c).tail(n_ - 1) = solver_->chol.solve(rhs.col(c));
  });
  const Eigen::RowVector3d centroid = (1.0 - t) * centroidA_ + t * centroidB_;
  X.rowwise() += centroid - X.colwise().mean();
  return X;
}

MatX3d MorphPath::solvedPositions(double t) const {
  checkT(t);
  return solve(t) + (1.0 - t) * endCorrection_[0] + t * endCorrection_[1];
}

MatX3d MorphPath::positions(double t) const {
  MatX3d X = solvedPositions(t);
  if (!holdVolume_) return X;
  const double target = (1.0 - t) * volumeA_ + t * volumeB_;
  const double volume = signedVolume(X, F_);
  // (An inside-out or flat frame, which no benchmark pair has produced, is left as solved.)
  if (!(volume > 0) || !(target > 0)) return X;
  const double scale = std::cbrt(target / volume);
  const Eigen::RowVector3d c = X.colwise().mean();
  X.rowwise() -= c;
  X *= scale;
  X.rowwise() += c;
  return X;
}

MatX3d MorphPath::normals(double t) const {
  checkT(t);
  MatX3d N(n_, 3);
  for (int v = 0; v < n_; ++v) {
    const Eigen::Vector3d log = vertexLog_.row(v).transpose();
    const Eigen::Vector3d back = rotationOf(log).transpose() * NB_.row(v).transpose();
    Eigen::Vector3d n = rotationOf(t * log) * ((1.0 - t) * NA_.row(v).transpose() + t * back);
    const double len = n.norm();
    if (len > 0) n /= len;
    N.row(v) = n.transpose();
  }
  return N;
}

MorphPathResult buildMorphPath(const MergedMesh& merged, const MorphPathOptions& options, Progress& progress) {
  MorphPathResult result;
  const int n = merged.vertexCount();
  auto cancelled = [&] {
    if (!progress.cancelled()) return false;
    result = {Status::Cancelled, "the morph path was cancelled", nullptr, {}};
    return true;
  };
  if (n < 3 || merged.faceCount() == 0 || merged.VB.rows() != n)
    return {Status::BadInput, "the morph path needs a merged mesh (merge the two models first)", nullptr, {}};
  const int threads = options.threads > 0 ? options.threads : parallelThreads();
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  progress.report(0.0, "morph path: rotations");
  Connectivity conn = buildConnectivity(merged.F, n);
  if (cancelled()) return result;
  const MeanAreas mean = meanAreas(merged);
  FacePolars polars = facePolars(merged, mean, options.minShapeQuality, threads, progress);
  if (cancelled()) return result;
  auto path = std::make_shared<MorphPath>();
  path->threads_ = threads;
  path->rotationLog_ = liftRotations(polars, conn, globalRotation(merged.VA, merged.VB));
  if (cancelled()) return result;
  FaceStretches stretches = faceStretches(merged, polars, path->rotationLog_);
  path->F_ = merged.F;
  path->VA_ = merged.VA;
  path->stretchFrame_ = std::move(stretches.frame);
  path->stretchScale_ = std::move(stretches.scale);
  path->degenerateSlot_ = std::move(stretches.degenerateSlot);
  path->degenerateEdgeB_ = std::move(stretches.degenerateEdgeB);
  path->n_ = n;
  path->vertexLog_ = vertexRotations(merged.F, path->rotationLog_, n);
  const bool hasNormals = merged.NA.rows() == n && merged.NB.rows() == n;
  path->NA_ = hasNormals ? merged.NA : vertexNormals(merged.VA, merged.F);
  path->NB_ = hasNormals ? merged.NB : vertexNormals(merged.VB, merged.F);
  path->centroidA_ = merged.VA.colwise().mean();
  path->centroidB_ = merged.VB.colwise().mean();
  path->volumeA_ = signedVolume(merged.VA, merged.F);
  path->volumeB_ = signedVolume(merged.VB, merged.F);
  path->holdVolume_ = options.holdVolume;
  path->endCorrection_[0] = path->endCorrection_[1] = MatX3d::Zero(n, 3);
  if (cancelled()) return result;
  const int nf = merged.faceCount();
  result.stats.followingFaces = static_cast<int>(path->degenerateEdgeB_.rows() / 3);
  result.stats.rigidFaces = nf - result.stats.followingFaces;
  const Eigen::VectorXd turn = path->turnAngles();
  result.stats.maxTurnDeg = turn.maxCoeff() * 180.0 / kPi;
  result.stats.overHalfTurnArea = (turn.array() > kPi).select(polars.area, 0.0).sum() / std::max(polars.area.sum(), 1e-300);
  result.stats.turnedPatches = turnedOverPatches(merged, conn, turn, polars.area, 1e-3);
  result.stats.rotationSeconds = seconds();
  progress.report(0.3, "morph path: factorisation");
  auto solver = std::make_shared<MorphPath::Solver>();
  path->weight_ = edgeWeights(merged, mean, options.edgeWeightFloor);
  const SupernodalCholesky::SpMat L = pinnedLaplacian(conn, path->weight_, n);
  // The factorisation is the stage's peak: what only the rotations needed goes first.
  conn = {};
  polars = {};
  solver->chol.analyzePattern(L);
  if (cancelled()) return result;
  if (!solver->chol.factorize(L, threads))
    return {Status::Failed, "the morph path's Laplacian is not positive definite (is the merged mesh connected?)", nullptr, {}};
  path->solver_ = solver;
  if (cancelled()) return result;
  result.stats.factorSeconds = seconds() - result.stats.rotationSeconds;

  const double built = seconds();
  progress.report(0.8, "morph path: checks");
  result.stats.conditionEstimate = estimateCondition(L, solver->chol);
  if (cancelled()) return result;
  path->endCorrection_[0] = merged.VA - path->solve(0.0);
  path->endCorrection_[1] = merged.VB - path->solve(1.0);
  const double diag = std::max(boundingBoxDiagonal(merged.VA), boundingBoxDiagonal(merged.VB));
  result.stats.endResidual = std::max(path->endCorrection_[0].rowwise().norm().maxCoeff(),
                                      path->endCorrection_[1].rowwise().norm().maxCoeff()) /
                             (diag > 0 ? diag : 1.0);
  result.path = std::move(path);
  result.stats.checkSeconds = seconds() - built;
  progress.report(1.0, "morph path");
  return result;
}

} // namespace spheremorph::core
