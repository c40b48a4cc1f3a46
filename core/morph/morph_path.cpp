#include "core/morph/morph_path.h"

#include "core/common/parallel_for.h"
#include "core/common/supernodal_cholesky.h"
#include "core/mesh/connectivity.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <queue>

namespace spheremorph::core {

const char* pathMethodName(PathMethod method) { return method == PathMethod::Rigid ? "rigid" : "linear"; }

bool parsePathMethod(const std::string& text, PathMethod& method) {
  if (text == "rigid") method = PathMethod::Rigid;
  else if (text == "linear") method = PathMethod::Linear;
  else return false;
  return true;
}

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

// The rotation of the polar decomposition of the affine map taking triangle (a0, a1) (edge vectors)
// with its unit normal onto (b0, b1) with its own; `stretch` gets the map's σ_max / σ_min.
Eigen::Matrix3d polarRotation(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b0,
                              const Eigen::Vector3d& b1, double& stretch) {
  Eigen::Matrix3d MA, MB;
  MA << a0, a1, a0.cross(a1).normalized();
  MB << b0, b1, b0.cross(b1).normalized();
  const Eigen::Matrix3d J = MB * MA.inverse();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  stretch = svd.singularValues()(0) / svd.singularValues()(2);
  Eigen::Matrix3d U = svd.matrixU();
  if ((U * svd.matrixV().transpose()).determinant() < 0) U.col(2) *= -1.0;
  return U * svd.matrixV().transpose();
}

// Per-face rotation logarithms (angle in [0, π]) and whether each face is reliable enough to use its own.
struct FaceRotations {
  MatX3d log;                 // #M x 3
  std::vector<char> own;      // #M: the face has a rotation of its own (not degenerate at either end)
  std::vector<char> reliable; // #M: ... and is well shaped and not stretched too far (leads the unwrapping)
  Eigen::VectorXd area;       // #M: area on A of the reliable faces (else 0)
};

FaceRotations faceRotations(const MergedMesh& m, const MorphPathOptions& options, int threads) {
  const int nf = m.faceCount();
  FaceRotations r;
  r.log = MatX3d::Zero(nf, 3);
  r.own.assign(static_cast<std::size_t>(nf), 0);
  r.reliable.assign(static_cast<std::size_t>(nf), 0);
  r.area = Eigen::VectorXd::Zero(nf);
  const int chunk = 4096, chunks = (nf + chunk - 1) / chunk;
  parallelFor(chunks, threads, [&](int c, int) {
    for (int f = c * chunk; f < std::min(nf, (c + 1) * chunk); ++f) {
      const Eigen::Vector3d a0 = m.VA.row(m.F(f, 1)) - m.VA.row(m.F(f, 0)), a1 = m.VA.row(m.F(f, 2)) - m.VA.row(m.F(f, 0));
      const Eigen::Vector3d b0 = m.VB.row(m.F(f, 1)) - m.VB.row(m.F(f, 0)), b1 = m.VB.row(m.F(f, 2)) - m.VB.row(m.F(f, 0));
      const double qa = shapeQuality(a0, a1, a1 - a0), qb = shapeQuality(b0, b1, b1 - b0);
      if (!(qa > 1e-9 && qb > 1e-9)) continue;
      double stretch = 0;
      const Eigen::AngleAxisd aa(polarRotation(a0, a1, b0, b1, stretch));
      if (!std::isfinite(aa.angle())) continue;
      r.log.row(f) = aa.angle() * aa.axis().transpose();
      r.own[static_cast<std::size_t>(f)] = 1;
      const bool agree = a0.cross(a1).dot(b0.cross(b1)) > 0;  // the face's normal does not turn over
      if (qa < options.minShapeQuality || qb < options.minShapeQuality || !(stretch <= options.maxStretchRatio) || !agree)
        continue;
      r.reliable[static_cast<std::size_t>(f)] = 1;
      r.area(f) = 0.5 * a0.cross(a1).norm();
    }
  });
  return r;
}

// The rotation vector of the best rigid fit of VA onto VB (Kabsch, vertices weighted equally).
Eigen::Vector3d globalRotationLog(const MatX3d& VA, const MatX3d& VB) {
  const MatX3d a = VA.rowwise() - VA.colwise().mean(), b = VB.rowwise() - VB.colwise().mean();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(a.transpose() * b, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1;
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(svd.matrixV() * D * svd.matrixU().transpose()));
  return aa.angle() * aa.axis();
}

// The representative (θ + 2πk)·axis of face rotation `log` closest to `target` (k in -2..2).
Eigen::Vector3d closestBranch(const Eigen::Vector3d& log, const Eigen::Vector3d& target) {
  double angle = log.norm();
  Eigen::Vector3d axis;
  if (angle > 1e-9) axis = log / angle;
  else if (target.norm() > 1e-9) axis = target.normalized(), angle = 0;  // identity: any axis works
  else return log;
  Eigen::Vector3d best = log;
  for (int k = -2; k <= 2; ++k) {
    const Eigen::Vector3d candidate = (angle + 2.0 * kPi * k) * axis;
    if ((candidate - target).squaredNorm() < (best - target).squaredNorm()) best = candidate;
  }
  return best;
}

// Unwraps the rotation logarithms across neighbouring faces in Prim's order on the face graph
// (the smallest rotation difference first, reliable faces before the others), from the reliable
// face nearest the global rotation ω0. A face takes the branch nearest the face it is reached from
// when the two are coherent, else the branch nearest ω0; degenerate faces copy that neighbour's.
MatX3d unwrapRotations(const FaceRotations& r, const Connectivity& conn, const Eigen::Vector3d& omega0,
                       double coherence) {
  const int nf = static_cast<int>(r.log.rows());
  MatX3d out = MatX3d::Zero(nf, 3);
  if (nf == 0) return out;
  int seed = 0;
  double bestScore = -1;
  for (int f = 0; f < nf; ++f) {
    if (!r.reliable[static_cast<std::size_t>(f)]) continue;
    const double gap = (closestBranch(r.log.row(f).transpose(), omega0) - omega0).norm();
    const double score = r.area(f) / (1.0 + 10.0 * gap);
    if (score > bestScore) bestScore = score, seed = f;
  }
  std::vector<char> done(static_cast<std::size_t>(nf), 0);
  struct Item {
    double cost;
    int face, from;
    bool operator<(const Item& o) const { return cost > o.cost; }  // min-heap
  };
  std::priority_queue<Item> queue;
  queue.push({0.0, seed, -1});
  const double laterCost = 8.0 * kPi;  // above any difference between two faces' rotations
  while (!queue.empty()) {
    const Item it = queue.top();
    queue.pop();
    if (done[static_cast<std::size_t>(it.face)]) continue;
    done[static_cast<std::size_t>(it.face)] = 1;
    const Eigen::Vector3d own = r.log.row(it.face).transpose();
    // The cost past the reliable/own offsets is the rotation difference to the face it came from.
    const bool coherent = it.from >= 0 && std::fmod(it.cost, laterCost) <= coherence;
    if (!r.own[static_cast<std::size_t>(it.face)])
      out.row(it.face) = it.from < 0 ? Eigen::RowVector3d(omega0.transpose()) : Eigen::RowVector3d(out.row(it.from));
    else if (coherent)
      out.row(it.face) = closestBranch(own, out.row(it.from).transpose()).transpose();
    else
      out.row(it.face) = closestBranch(own, omega0).transpose();
    const Eigen::Vector3d here = out.row(it.face).transpose();
    for (int k = 0; k < 3; ++k) {
      const int twin = conn.twin[static_cast<std::size_t>(3 * it.face + k)];
      if (twin < 0 || done[static_cast<std::size_t>(Connectivity::face(twin))]) continue;
      const int g = Connectivity::face(twin);
      const auto gi = static_cast<std::size_t>(g);
      const double diff = r.own[gi] ? (closestBranch(r.log.row(g).transpose(), here) - here).norm() : 0.0;
      const double cost = (r.reliable[gi] ? 0.0 : r.own[gi] ? laterCost : 2.0 * laterCost) + diff;
      queue.push({cost, g, it.face});
    }
  }
  return out;
}

// The unwrapped rotation vectors averaged over growing face neighbourhoods (`passes` rounds of
// each face with its three neighbours).
MatX3d smoothRotations(const MatX3d& log, const Connectivity& conn, int passes) {
  MatX3d smooth = log;
  for (int it = 0; it < passes; ++it) {
    MatX3d next(smooth.rows(), 3);
    for (Eigen::Index f = 0; f < smooth.rows(); ++f) {
      Eigen::RowVector3d sum = smooth.row(f);
      for (int k = 0; k < 3; ++k) sum += smooth.row(Connectivity::face(conn.twin[static_cast<std::size_t>(3 * f + k)]));
      next.row(f) = sum / 4.0;
    }
    smooth = std::move(next);
  }
  return smooth;
}

// Keeps the rotation of every reliable face that agrees with its neighbourhood's (within the
// coherence angle of the smoothed field); every other face follows the global rotation ω0. In a
// turbulent map (neighbouring faces turned every which way) per-face rotations contradict each
// other and the least-squares solve folds the surface between them; following ω0 there gives those
// faces the straight-line stretch in the frame of the whole model's turn. Returns the rigid faces.
int keepCoherentRotations(MatX3d& log, const FaceRotations& r, const Connectivity& conn, const Eigen::Vector3d& omega0,
                          const MorphPathOptions& options) {
  const MatX3d smooth = smoothRotations(log, conn, options.coherencePasses);
  const double limit = options.coherenceDeg * kPi / 180.0;
  int rigid = 0;
  for (Eigen::Index f = 0; f < log.rows(); ++f) {
    if (r.reliable[static_cast<std::size_t>(f)] && (log.row(f) - smooth.row(f)).norm() <= limit) {
      ++rigid;
      continue;
    }
    log.row(f) = closestBranch(omega0, smooth.row(f).transpose()).transpose();
  }
  return rigid;
}

// Lower triangle of the normal equations Σ_h (x_to − x_from − g_h)² over the half-edges, with
// vertex 0 pinned (unknown i is vertex i + 1).
SupernodalCholesky::SpMat pinnedLaplacian(const MatX3i& F, int n) {
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(static_cast<std::size_t>(F.rows()) * 9);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = F(f, k) - 1, j = F(f, (k + 1) % 3) - 1;
      if (i >= 0) trip.emplace_back(i, i, 1.0);
      if (j >= 0) trip.emplace_back(j, j, 1.0);
      if (i >= 0 && j >= 0) trip.emplace_back(std::max(i, j), std::min(i, j), -1.0);
    }
  SupernodalCholesky::SpMat L(n - 1, n - 1);
  L.setFromTriplets(trip.begin(), trip.end());
  L.makeCompressed();
  return L;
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

double maxRowDistance(const MatX3d& X, const MatX3d& Y) {
  return X.rows() ? (X - Y).rowwise().norm().maxCoeff() : 0.0;
}

} // namespace

MatX3d MorphPath::positions(double t) const {
  if (!(t >= 0.0 && t <= 1.0)) throw Error(Status::BadInput, "the morph parameter t must lie in [0, 1], got " + std::to_string(t));
  const Eigen::Index nf = F_.rows();
  MatX3d target(3 * nf, 3);
  const int chunk = 8192, chunks = static_cast<int>((nf + chunk - 1) / chunk);
  parallelFor(chunks, threads_, [&](int c, int) {
    for (Eigen::Index f = static_cast<Eigen::Index>(c) * chunk; f < std::min<Eigen::Index>(nf, (c + 1) * chunk); ++f) {
      const Eigen::Matrix3d R = rotationOf(t * rotationLog_.row(f).transpose());
      for (int k = 0; k < 3; ++k) {
        const Eigen::Index h = 3 * f + k;
        target.row(h) = (R * ((1.0 - t) * halfEdgeA_.row(h) + t * halfEdgeB_.row(h)).transpose()).transpose();
      }
    }
  });
  MatX3d rhs = MatX3d::Zero(n_ - 1, 3);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = F_(f, k) - 1, j = F_(f, (k + 1) % 3) - 1;
      if (j >= 0) rhs.row(j) += target.row(3 * f + k);
      if (i >= 0) rhs.row(i) -= target.row(3 * f + k);
    }
  MatX3d X = MatX3d::Zero(n_, 3);
  parallelFor(3, std::min(3, threads_), [&](int c, int) {
    X.col(c).tail(n_ - 1) = solver_->chol.solve(rhs.col(c));
  });
  const Eigen::RowVector3d centroid = (1.0 - t) * centroidA_ + t * centroidB_;
  X.rowwise() += centroid - X.colwise().mean();
  return X;
}

MatX3d MorphPath::normals(double t) const {
  if (!(t >= 0.0 && t <= 1.0)) throw Error(Status::BadInput, "the morph parameter t must lie in [0, 1], got " + std::to_string(t));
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
  const Connectivity conn = buildConnectivity(merged.F, n);
  const FaceRotations rotations = faceRotations(merged, options, threads);
  if (cancelled()) return result;
  auto path = std::make_shared<MorphPath>();
  const Eigen::Vector3d omega0 = globalRotationLog(merged.VA, merged.VB);
  path->rotationLog_ = unwrapRotations(rotations, conn, omega0, options.coherenceDeg * kPi / 180.0);
  const int coherent = keepCoherentRotations(path->rotationLog_, rotations, conn, omega0, options);
  if (cancelled()) return result;
  result.stats.rotationSeconds = seconds();
  progress.report(0.3, "morph path: factorisation");
  auto solver = std::make_shared<MorphPath::Solver>();
  const SupernodalCholesky::SpMat L = pinnedLaplacian(merged.F, n);
  solver->chol.analyzePattern(L);
  if (cancelled()) return result;
  if (!solver->chol.factorize(L, threads))
    return {Status::Failed, "the morph path's Laplacian is not positive definite (is the merged mesh connected?)", nullptr, {}};
  if (cancelled()) return result;
  result.stats.factorSeconds = seconds() - result.stats.rotationSeconds;
  progress.report(0.7, "morph path: edges");
  const int nf = merged.faceCount();
  path->halfEdgeA_.resize(3 * nf, 3);
  path->halfEdgeB_.resize(3 * nf, 3);
  for (int f = 0; f < nf; ++f) {
    const Eigen::Matrix3d Rt = rotationOf(path->rotationLog_.row(f).transpose()).transpose();
    for (int k = 0; k < 3; ++k) {
      const int i = merged.F(f, k), j = merged.F(f, (k + 1) % 3);
      path->halfEdgeA_.row(3 * f + k) = merged.VA.row(j) - merged.VA.row(i);
      path->halfEdgeB_.row(3 * f + k) = (Rt * (merged.VB.row(j) - merged.VB.row(i)).transpose()).transpose();
    }
  }
  path->vertexLog_ = MatX3d::Zero(n, 3);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) path->vertexLog_.row(merged.F(f, k)) += path->rotationLog_.row(f);
  Eigen::VectorXd count = Eigen::VectorXd::Zero(n);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) count(merged.F(f, k)) += 1.0;
  for (int v = 0; v < n; ++v)
    if (count(v) > 0) path->vertexLog_.row(v) /= count(v);
  const bool hasNormals = merged.NA.rows() == n && merged.NB.rows() == n;
  path->NA_ = hasNormals ? merged.NA : vertexNormals(merged.VA, merged.F);
  path->NB_ = hasNormals ? merged.NB : vertexNormals(merged.VB, merged.F);
  path->F_ = merged.F;
  path->centroidA_ = merged.VA.colwise().mean();
  path->centroidB_ = merged.VB.colwise().mean();
  path->n_ = n;
  path->threads_ = threads;
  path->solver_ = solver;
  if (cancelled()) return result;

  const double built = seconds();
  progress.report(0.8, "morph path: checks");
  result.stats.rigidFaces = coherent;
  result.stats.followingFaces = nf - coherent;
  result.stats.maxTurnDeg = path->rotationLog_.rowwise().norm().maxCoeff() * 180.0 / kPi;
  result.stats.conditionEstimate = estimateCondition(L, solver->chol);
  const double diag = std::max(boundingBoxDiagonal(merged.VA), boundingBoxDiagonal(merged.VB));
  result.stats.endResidual =
      std::max(maxRowDistance(path->positions(0.0), merged.VA), maxRowDistance(path->positions(1.0), merged.VB)) /
      (diag > 0 ? diag : 1.0);
  result.path = std::move(path);
  result.stats.checkSeconds = seconds() - built;
  progress.report(1.0, "morph path");
  return result;
}

} // namespace spheremorph::core
