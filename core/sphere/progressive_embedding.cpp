#include "core/sphere/progressive_embedding.h"

#include "core/sphere/sphere_geometry.h"
#include "core/sphere/star_placement.h"
#include "core/sphere/vertex_barrier.h"

#include <Eigen/Dense>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

namespace spheremorph::core {

namespace {

// A half-edge collapse v -> u, recorded so that it can be undone.
struct CollapseRecord {
  int v = -1, u = -1;
  int modBegin = 0, modEnd = 0;  // range in the (face, slot) list of faces where v became u
  int removed[2] = {-1, -1};     // the two faces that vanished
};

struct QueueEntry {
  double key;
  int v, u;                 // remove v, keep u
  unsigned stampV, stampU;  // vertex versions when queued
  bool operator<(const QueueEntry& o) const { return key > o.key; }  // min-heap
};

class Simplifier {
public:
  Simplifier(const MatX3i& F, int nV, const MatX3d& P) : F_(F), P_(P), vf_(nV), alive_(nV, 1), version_(nV, 0), mark_(nV, 0) {
    faceAlive_.assign(F.rows(), 1);
    for (int f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) vf_[F(f, k)].push_back(f);
    aliveCount_ = 0;
    for (int v = 0; v < nV; ++v) aliveCount_ += vf_[v].empty() ? 0 : 1;
    for (int v = 0; v < nV; ++v)
      if (vf_[v].empty()) alive_[v] = 0;
    mass_.assign(nV, 0.0);
    for (int f = 0; f < F.rows(); ++f) {
      const double a = (P.row(F(f, 1)) - P.row(F(f, 0))).cross(P.row(F(f, 2)) - P.row(F(f, 0))).norm() / 6.0;
      for (int k = 0; k < 3; ++k) mass_[F(f, k)] += a;
    }
  }

  MatX3i F_;
  const MatX3d& P_;
  std::vector<std::vector<int>> vf_;
  std::vector<char> alive_, faceAlive_;
  std::vector<unsigned> version_;
  std::vector<unsigned> mark_;
  unsigned markStamp_ = 0;
  int aliveCount_ = 0;
  std::vector<CollapseRecord> records_;
  // Model area each vertex stands for: a third of its faces' areas, plus the mass of every vertex
  // collapsed into it while it is kept (undone in reverse during the refinement).
  std::vector<double> mass_;
  std::vector<std::pair<int, int>> mods_;

  void neighbours(int v, std::vector<int>& out) {
    out.clear();
    ++markStamp_;
    for (int f : vf_[v])
      for (int k = 0; k < 3; ++k) {
        const int w = F_(f, k);
        if (w != v && mark_[w] != markStamp_) {
          mark_[w] = markStamp_;
          out.push_back(w);
        }
      }
  }

  bool linkCondition(int v, int u) {
    neighbours(u, nu_);
    if (std::find(nu_.begin(), nu_.end(), v) == nu_.end()) return false;
    neighbours(v, nv_);
    ++markStamp_;
    for (int w : nu_) mark_[w] = markStamp_;
    int common = 0;
    for (int w : nv_)
      if (mark_[w] == markStamp_) ++common;
    return common == 2;  // the link of the edge: exactly the two opposite vertices
  }

  double key(int v, int u) {
    const double len = (P_.row(v) - P_.row(u)).norm();
    const int newValence = static_cast<int>(vf_[u].size() + vf_[v].size()) - 4;
    return len * (1.0 + 0.3 * std::max(0, newValence - 8));
  }

  void push(std::priority_queue<QueueEntry>& q, int a, int b) {
    // Keep the vertex farther from the centre (the convex-hull skeleton of the thesis).
    int v = a, u = b;
    if (P_.row(a).squaredNorm() > P_.row(b).squaredNorm()) std::swap(v, u);
    q.push({key(v, u), v, u, version_[v], version_[u]});
  }

  void collapse(int v, int u) {
    CollapseRecord r;
    r.v = v;
    r.u = u;
    r.modBegin = static_cast<int>(mods_.size());
    int nr = 0;
    for (int f : vf_[v]) {
      int slotV = -1;
      bool hasU = false;
      for (int k = 0; k < 3; ++k) {
        if (F_(f, k) == v) slotV = k;
        if (F_(f, k) == u) hasU = true;
      }
      if (hasU) {
        r.removed[nr++] = f;
      } else {
        F_(f, slotV) = u;
        vf_[u].push_back(f);
        mods_.emplace_back(f, slotV);
      }
    }
    r.modEnd = static_cast<int>(mods_.size());
    for (int i = 0; i < 2; ++i) {
      const int f = r.removed[i];
      faceAlive_[f] = 0;
      for (int k = 0; k < 3; ++k) {
        const int w = F_(f, k);
        if (w == v) continue;
        auto& list = vf_[w];
        list.erase(std::find(list.begin(), list.end(), f));
      }
    }
    vf_[v].clear();
    mass_[u] += mass_[v];
    alive_[v] = 0;
    --aliveCount_;
    ++version_[u];
    ++version_[v];
    records_.push_back(r);
  }

  // Collapses until four vertices are left. Returns false if it got stuck or was cancelled.
  bool run(const Progress& progress) {
    std::priority_queue<QueueEntry> q;
    std::vector<int> ring;
    const int nV = static_cast<int>(vf_.size());
    // Every edge's cost (0.68 s at 1.5M faces): polled as the collapses are.
    auto pushAll = [&] {
      for (int v = 0; v < nV; ++v) {
        if (v % 4096 == 0 && progress.cancelled()) return false;
        if (!alive_[v]) continue;
        neighbours(v, ring);
        for (int w : ring)
          if (w > v) push(q, v, w);
      }
      return true;
    };
    if (!pushAll()) return false;
    int sinceCheck = 0;
    while (aliveCount_ > 4) {
      if (q.empty()) {
        const int before = aliveCount_;
        if (!pushAll()) return false;
        bool progressMade = false;
        while (!q.empty() && aliveCount_ > 4) {
          if (tryPop(q, ring)) progressMade = true;
        }
        if (!progressMade && aliveCount_ == before) return false;
        continue;
      }
      tryPop(q, ring);
      if (++sinceCheck == 4096) {
        sinceCheck = 0;
        if (progress.cancelled()) return false;
      }
    }
    return true;
  }

private:
  std::vector<int> nu_, nv_;

  bool tryPop(std::priority_queue<QueueEntry>& q, std::vector<int>& ring) {
    const QueueEntry e = q.top();
    q.pop();
    if (!alive_[e.v] || !alive_[e.u] || version_[e.v] != e.stampV || version_[e.u] != e.stampU) return false;
    if (!linkCondition(e.v, e.u)) return false;
    collapse(e.v, e.u);
    neighbours(e.u, ring);
    for (int w : ring) push(q, e.u, w);
    return true;
  }
};

// Passes a cancel through to the level sweeps without letting them report their own fractions.
class CancelOnly : public Progress {
public:
  explicit CancelOnly(Progress& parent) : parent_(parent) {}
  [[nodiscard]] bool cancelled() const override { return parent_.cancelled(); }

private:
  Progress& parent_;
};

// The rotation R (det +1) that best maps rows of A onto rows of B (Kabsch).
Eigen::Matrix3d bestRotation(const Eigen::Matrix<double, 4, 3>& A, const Eigen::Matrix<double, 4, 3>& B) {
  const Eigen::Matrix3d H = A.transpose() * B;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1;
  return svd.matrixV() * D * svd.matrixU().transpose();
}

// A level's margins, as faceMargins() gives the fine mesh's but from the model area the level's
// faces stand for: face f gets Σ_corners mass / valence, so that the coarse map already gives each
// part of the model its share of the sphere and the fine level only refines it. With margins
// uniform across a level instead, the fine level's first 30 sweeps left 6.7 % of camel's and
// man's faces below their margins (now under 3 %: both end phase one there) and bull refined to
// 198k faces ended with p99/p1 115 (now 66).
Eigen::VectorXd levelFaceMargins(const MatX3i& levelF, const std::vector<std::vector<int>>& vf,
                                 const std::vector<double>& mass, double eps) {
  const int nf = static_cast<int>(levelF.rows());
  Eigen::VectorXd m(nf);
  for (int f = 0; f < nf; ++f) {
    double w = 0;
    for (int k = 0; k < 3; ++k) w += mass[levelF(f, k)] / static_cast<double>(vf[levelF(f, k)].size());
    m[f] = w;
  }
  const double total = m.sum();
  if (total > 0) m *= eps * nf / total;
  else m.setConstant(eps);
  return m.cwiseMax(kMinSafeDet);
}

} // namespace

ProgressiveEmbedding progressiveEmbedding(const MatX3i& F0, int nV, const MatX3d& P, double eps, Progress& progress) {
  ProgressiveEmbedding out;
  const int nF = static_cast<int>(F0.rows());
  if (nV < 4 || nF != 2 * nV - 4) {
    out.message = "the mesh is not a closed genus-0 triangulation (#F != 2#V - 4)";
    return out;
  }
  Simplifier s(F0, nV, P);
  if (progress.cancelled() || !s.run(progress)) {
    out.cancelled = progress.cancelled();
    out.message = out.cancelled ? "cancelled" : "mesh simplification got stuck before reaching a tetrahedron";
    return out;
  }
  progress.report(0.1, "simplifying");
  out.X = MatX3d::Zero(nV, 3);
  MatX3d& X = out.X;

  // Base tetrahedron: a regular one, rotated to match the targets of its four vertices.
  std::vector<int> base;
  for (int v = 0; v < nV; ++v)
    if (s.alive_[v]) base.push_back(v);
  std::vector<int> baseFaces;
  for (int f = 0; f < nF; ++f)
    if (s.faceAlive_[f]) baseFaces.push_back(f);
  if (base.size() != 4 || baseFaces.size() != 4) {
    out.message = "simplification did not end in a tetrahedron";
    return out;
  }
  Eigen::Matrix<double, 4, 3> T, B;
  T << 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1;
  T /= std::sqrt(3.0);
  {
    // Orientation: face baseFaces[0] must be positive, else swap two vertices.
    auto index = [&](int v) { return static_cast<int>(std::find(base.begin(), base.end(), v) - base.begin()); };
    const int f = baseFaces[0];
    const double d = tripleProduct(T.row(index(s.F_(f, 0))).transpose(), T.row(index(s.F_(f, 1))).transpose(),
                                   T.row(index(s.F_(f, 2))).transpose());
    if (d < 0) std::swap(base[0], base[1]);
    for (int i = 0; i < 4; ++i) {
      Eigen::Vector3d p = P.row(base[i]).transpose();
      B.row(i) = p.norm() > 0 ? p.normalized().transpose() : Eigen::RowVector3d(0, 0, 0);
    }
    const Eigen::Matrix3d R = bestRotation(T, B);
    for (int i = 0; i < 4; ++i) X.row(base[i]) = (R * T.row(i).transpose()).transpose();
  }

  // Refinement: undo the collapses in reverse order.
  auto& F = s.F_;
  auto& vf = s.vf_;
  int alive = 4;
  auto levelMu = [&](int count) { return 0.05 * std::sqrt(8.0 * M_PI / std::max(4, 2 * count - 4)); };  // as bs.muStart
  auto levelEps = [&](int count) { return eps * nF / std::max(4.0, 2.0 * count - 4); };
  double nextLevel = 12;
  const double totalRecords = static_cast<double>(s.records_.size());
  for (int r = static_cast<int>(s.records_.size()) - 1; r >= 0; --r) {
    if (r % 4096 == 0 && progress.cancelled()) {  // between levels, too (0.8 s of insertions at 1.2M faces)
      out.cancelled = true;
      out.message = "cancelled";
      return out;
    }
    const CollapseRecord& rec = s.records_[r];
    const int v = rec.v, u = rec.u;
    // Restore the faces.
    for (int i = rec.modBegin; i < rec.modEnd; ++i) {
      const auto [f, slot] = s.mods_[i];
      F(f, slot) = v;
      auto& lu = vf[u];
      lu.erase(std::find(lu.begin(), lu.end(), f));
      vf[v].push_back(f);
    }
    s.mass_[u] -= s.mass_[v];
    for (int i = 0; i < 2; ++i) {
      const int f = rec.removed[i];
      s.faceAlive_[f] = 1;
      for (int k = 0; k < 3; ++k) vf[F(f, k)].push_back(f);
    }
    const bool placed = placeNearKept(v, u, F, vf, X);
    if (!placed) {
      out.message = "could not re-insert vertex " + std::to_string(v) + " inside its star";
      return out;
    }
    ++alive;
    // Local relaxation of the two vertices whose stars changed.
    const double mu = levelMu(alive);
    for (int w : {v, u, v}) relaxInStar(w, rowOf(P, w), mu, F, vf, X);
    // (No level at the full mesh: the fine optimisation follows with the same objective and its
    // own phase one; those sweeps were 30 % of the start on bunny00@2 and changed no quantile.)
    if (alive >= nextLevel && r > 0) {
      // Smoothing sweeps over all vertices present, at this level's barrier weight and margin.
      nextLevel = alive * 1.8;
      ++out.levels;
      // The level's faces, its area margins, and the barrier method of the fine level with a
      // short schedule: phase one (20 sweeps; with 15, bull and man refined to 198k and 560k
      // faces ended at p99/p1 90 and 270, against 66 and 174) and a few sweeps at this level's
      // weight, so that the next insertions start from well-shaped triangles.
      MatX3i levelF(2 * alive - 4, 3);
      int nf = 0;
      for (int f = 0; f < nF; ++f)
        if (s.faceAlive_[f]) levelF.row(nf++) = F.row(f);
      levelF.conservativeResize(nf, 3);
      const Eigen::VectorXd levelMargins = levelFaceMargins(levelF, vf, s.mass_, levelEps(alive));
      BarrierSettings bs;
      bs.muStart = bs.muEnd = 0.05;
      bs.sweepsPerStage = bs.maxSweeps = 3;
      bs.phaseOneSweeps = 20;
      bs.newtonPhaseOneSteps = 0;  // the levels' faces below margin are lifted by the next levels' sweeps
      bs.threads = alive > 4000 ? 2 : 1;
      CancelOnly quiet(progress);
      const BarrierStats st = optimizeBarrier(X, levelF, P, levelMargins, bs, quiet);
      out.vertexUpdates += static_cast<long long>(st.sweeps) * alive;
      if (progress.cancelled()) {
        out.cancelled = true;
        out.message = "cancelled";
        return out;
      }
      progress.report(0.1 + 0.9 * (totalRecords - r) / std::max(1.0, totalRecords), "building a fold-free start");
    }
  }
  out.ok = true;
  return out;
}

} // namespace spheremorph::core
