#include "core/sphere/sphere_hierarchy.h"

#include "core/merge/sphere_predicates.h"
#include "core/sphere/sphere_geometry.h"
#include "core/sphere/star_placement.h"
#include "core/sphere/surface_parameters.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace spheremorph::core {

namespace {

// A candidate collapse in the queue, valid while both vertices keep the versions it saw.
struct Candidate {
  double length;
  int v, u;
  unsigned stampV, stampU;
  bool operator<(const Candidate& o) const { return length > o.length; }  // shortest first
};

// True when face (a, b, c) is positively oriented, exactly and with det[a b c] over `margin`.
bool positive(const MatX3d& X, int a, int b, int c, double margin = kMinSafeDet) {
  const Eigen::Vector3d xa = rowOf(X, a), xb = rowOf(X, b), xc = rowOf(X, c);
  return sphereOrientation(xa, xb, xc) > 0 && xa.dot(xb.cross(xc)) > margin;
}

// True when every face of v is positive() with that margin.
bool starPositive(int v, const MatX3i& F, const std::vector<std::vector<int>>& vf, const MatX3d& X, double margin) {
  return std::all_of(vf[v].begin(), vf[v].end(), [&](int f) { return positive(X, F(f, 0), F(f, 1), F(f, 2), margin); });
}

// The smallest det a carried point may give a face of a level with `count` vertices: 1e-4 of the
// mean. A point accepted at det 1e-14 left the next insertions nearby no room (dino at 1,000
// vertices: no admissible point next to the vertex collapsed into).
double levelMargin(int count) { return std::max(kMinSafeDet, 1e-4 * 8 * M_PI / std::max(4, 2 * count - 4)); }

// Sweeps that move re-inserted vertices towards their targets.
constexpr int kTargetSweeps = 20;

// Moves v along the arc towards t, the whole way or the largest of 1/2, 1/4, ... 1/16 of it that keeps
// its star positive; true when it reached t.
bool moveTowards(int v, const Eigen::Vector3d& t, const MatX3i& F, const std::vector<std::vector<int>>& vf, MatX3d& X) {
  const Eigen::Vector3d x = rowOf(X, v);
  const double margin = levelMargin(static_cast<int>(X.rows()));
  for (double s = 1; s >= 1.0 / 16; s *= 0.5) {
    X.row(v) = s == 1 ? t.transpose() : (x + s * (t - x)).normalized().transpose();
    if (starPositive(v, F, vf, X, margin)) return s == 1;
  }
  X.row(v) = x.transpose();
  return false;
}

// Barrier sweeps (improveVertex) over the vertices left off their targets and their neighbours,
// each pulled towards its target: where the targets fold, those vertices end as near as the
// barrier lets them rather than next to the vertex they were collapsed into (the coarse vertices
// stay where the coarse map put them: the pairs are among them).
void relaxTowards(const std::vector<int>& off, const MatX3d& target, const std::vector<char>& coarse, const MatX3i& F,
                  const std::vector<std::vector<int>>& vf, MatX3d& X, const Progress& progress) {
  std::vector<char> in(coarse);
  std::vector<int> region;
  for (int v : off)
    for (int f : vf[v])
      for (int k = 0; k < 3; ++k)
        if (!in[F(f, k)]) {
          in[F(f, k)] = 1;
          region.push_back(F(f, k));
        }
  const double mu = 0.1 * 8 * M_PI / static_cast<double>(F.rows());  // a tenth of a face's area on the sphere
  for (int sweep = 0; sweep < kTargetSweeps && !progress.cancelled(); ++sweep)
    for (int v : region) relaxInStar(v, target.row(v).transpose(), mu, F, vf, X);
}

// The simplification: a queue of edges by surface length, collapses checked on the sphere.
class Collapser {
public:
  Collapser(const MatX3d& V, const MatX3i& F, const MatX3d& sphere, const std::vector<int>& keep)
      : V_(V), X_(sphere), vf_(V.rows()), version_(V.rows(), 0), mark_(V.rows(), 0), kept_(V.rows(), 0),
        params_(V.rows(), F.rows()) {
    h_.levelF = F;
    h_.faceAlive.assign(F.rows(), 1);
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) vf_[F(f, k)].push_back(static_cast<int>(f));
    for (int v : keep) kept_[v] = 1;
    alive_ = static_cast<int>(V.rows());
  }

  SphereHierarchy run(int target, const Progress& progress) {
    for (int v = 0; v < static_cast<int>(vf_.size()); ++v) {
      if (v % 4096 == 0 && progress.cancelled()) break;
      neighbours(v);
      for (int w : ring_)
        if (w > v) push(v, w);
    }
    for (long long n = 0; alive_ > std::max(4, target) && !queue_.empty(); ++n) {
      if (n % 4096 == 0 && progress.cancelled()) break;
      const Candidate c = queue_.top();
      queue_.pop();
      if (version_[c.v] != c.stampV || version_[c.u] != c.stampU || vf_[c.v].empty() || vf_[c.u].empty()) continue;
      if (tryCollapse(c.v, c.u) || tryCollapse(c.u, c.v)) {
        const int kept = vf_[c.v].empty() ? c.u : c.v;
        neighbours(kept);
        for (int w : ring_) push(kept, w);
      }
    }
    finish();
    return std::move(h_);
  }

private:
  const MatX3d& V_;
  const MatX3d& X_;
  SphereHierarchy h_;
  std::vector<std::vector<int>> vf_;
  std::vector<unsigned> version_, mark_;
  std::vector<char> kept_;
  unsigned stamp_ = 0;
  int alive_ = 0;
  std::vector<int> ring_, ringV_, ringU_;
  std::priority_queue<Candidate> queue_;
  SurfaceParameters params_;

  void neighbours(int v, std::vector<int>& out) {
    out.clear();
    ++stamp_;
    for (int f : vf_[v])
      for (int k = 0; k < 3; ++k) {
        const int w = h_.levelF(f, k);
        if (w != v && mark_[w] != stamp_) {
          mark_[w] = stamp_;
          out.push_back(w);
        }
      }
  }
  void neighbours(int v) { neighbours(v, ring_); }

  void push(int a, int b) {
    queue_.push({(V_.row(a) - V_.row(b)).norm(), a, b, version_[a], version_[b]});
  }

  // The link condition: v and u share exactly the two opposite vertices of their edge.
  bool linkCondition(int v, int u) {
    neighbours(v, ringV_);
    neighbours(u, ringU_);
    ++stamp_;
    for (int w : ringU_) mark_[w] = stamp_;
    return std::count_if(ringV_.begin(), ringV_.end(), [&](int w) { return mark_[w] == stamp_; }) == 2;
  }

  // Removes v into u if that keeps every moved face positive on the sphere.
  bool tryCollapse(int v, int u) {
    if (kept_[v] || !linkCondition(v, u)) return false;
    const MatX3i& F = h_.levelF;
    for (int f : vf_[v]) {
      int c[3] = {F(f, 0), F(f, 1), F(f, 2)};
      if (c[0] == u || c[1] == u || c[2] == u) continue;
      for (int& w : c)
        if (w == v) w = u;
      if (!positive(X_, c[0], c[1], c[2])) return false;
    }
    collapse(v, u);
    return true;
  }

  void collapse(int v, int u) {
    params_.collapse(v, u, h_.levelF, vf_[v], V_);
    SphereCollapse r{v, u, static_cast<int>(h_.slots.size()), 0, {-1, -1}};
    int removed = 0;
    for (int f : vf_[v]) {
      int slot = 0;
      while (h_.levelF(f, slot) != v) ++slot;
      if (h_.levelF(f, (slot + 1) % 3) == u || h_.levelF(f, (slot + 2) % 3) == u) {
        r.removed[removed++] = f;
      } else {
        h_.levelF(f, slot) = u;
        vf_[u].push_back(f);
        h_.slots.emplace_back(f, slot);
      }
    }
    r.slotsEnd = static_cast<int>(h_.slots.size());
    for (int f : r.removed) {
      h_.faceAlive[f] = 0;
      for (int k = 0; k < 3; ++k) {
        const int w = h_.levelF(f, k);
        if (w != v) vf_[w].erase(std::find(vf_[w].begin(), vf_[w].end(), f));
      }
    }
    vf_[v].clear();
    ++version_[v];
    ++version_[u];
    --alive_;
    h_.collapses.push_back(r);
  }

  // The coarse level's vertices and faces, renumbered.
  void finish() {
    std::vector<int> index(vf_.size(), -1);
    for (int v = 0; v < static_cast<int>(vf_.size()); ++v)
      if (!vf_[v].empty()) {
        index[v] = static_cast<int>(h_.coarseVertices.size());
        h_.coarseVertices.push_back(v);
      }
    h_.coarseF.resize(std::count(h_.faceAlive.begin(), h_.faceAlive.end(), 1), 3);
    std::vector<int> faceIndex(h_.levelF.rows(), -1);
    int n = 0;
    for (Eigen::Index f = 0; f < h_.levelF.rows(); ++f)
      if (h_.faceAlive[f]) {
        for (int k = 0; k < 3; ++k) h_.coarseF(n, k) = index[h_.levelF(f, k)];
        faceIndex[f] = n++;
      }
    h_.parameterFace.assign(vf_.size(), -1);
    h_.parameterBary = std::move(params_.bary);
    for (std::size_t v = 0; v < vf_.size(); ++v)
      if (params_.face[v] >= 0) h_.parameterFace[v] = faceIndex[params_.face[v]];
  }
};

} // namespace

SphereHierarchy simplifyOnSphere(const MatX3d& V, const MatX3i& F, const MatX3d& sphere, const std::vector<int>& keep,
                                 int targetVertices, Progress& progress) {
  return Collapser(V, F, sphere, keep).run(targetVertices, progress);
}

MatX3d coarseRows(const SphereHierarchy& h, const MatX3d& M) {
  MatX3d out(h.coarseVertices.size(), M.cols());
  for (std::size_t i = 0; i < h.coarseVertices.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = M.row(h.coarseVertices[i]);
  return out;
}

ProlongedSphereMap prolongSphereMap(const SphereHierarchy& h, const MatX3d& moved,
                                    Progress& progress) {
  ProlongedSphereMap out;
  const int nv = static_cast<int>(h.parameterFace.size());
  // Where the moved coarse map puts each removed vertex's point of the coarse surface.
  MatX3d target(nv, 3);
  for (int v = 0; v < nv; ++v) {
    const int f = h.parameterFace[v];
    if (f < 0) continue;
    Eigen::Vector3d y = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) y += h.parameterBary[v][k] * Eigen::Vector3d(moved.row(h.coarseF(f, k)));
    target.row(v) = y.normalized().transpose();
  }
  std::vector<char> coarse(nv, 0);
  for (std::size_t i = 0; i < h.coarseVertices.size(); ++i) {
    target.row(h.coarseVertices[i]) = moved.row(static_cast<Eigen::Index>(i));
    coarse[h.coarseVertices[i]] = 1;
  }
  out.sphere = target;
  // Undo the collapses in reverse order, each vertex at its target where its star stays positive.
  MatX3i F = h.levelF;
  std::vector<std::vector<int>> vf(nv);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    if (h.faceAlive[f])
      for (int k = 0; k < 3; ++k) vf[F(f, k)].push_back(static_cast<int>(f));
  std::vector<int> off;  // vertices not at their targets
  for (int r = static_cast<int>(h.collapses.size()) - 1; r >= 0; --r) {
    if (r % 4096 == 0 && progress.cancelled()) return out;
    const SphereCollapse& c = h.collapses[r];
    for (int i = c.slotsBegin; i < c.slotsEnd; ++i) {
      const auto [f, slot] = h.slots[i];
      F(f, slot) = c.v;
      vf[c.u].erase(std::find(vf[c.u].begin(), vf[c.u].end(), f));
      vf[c.v].push_back(f);
    }
    for (int f : c.removed)
      for (int k = 0; k < 3; ++k) vf[F(f, k)].push_back(f);
    out.sphere.row(c.v) = target.row(c.v);
    if (!starPositive(c.v, F, vf, out.sphere, levelMargin(nv - r))) {
      off.push_back(c.v);
      if (!placeNearKept(c.v, c.u, F, vf, out.sphere)) return out;
      // As the multi-resolution start does: the two stars that changed relax, or the next
      // insertions nearby find only slivers (camel at 500 vertices: a star of det 2e-14).
      const double mu = 0.1 * 8 * M_PI / (2.0 * (nv - r) - 4);
      for (int w : {c.v, c.u, c.v})
        if (!coarse[w]) relaxInStar(w, target.row(w).transpose(), mu, F, vf, out.sphere);
    }
  }
  // An intermediate level's long edges can fold where the full level does not: move the vertices
  // placed off their targets towards them, each as far as its star stays positive.
  for (int sweep = 0; sweep < kTargetSweeps && !off.empty() && !progress.cancelled(); ++sweep) {
    std::vector<int> still;
    for (int v : off)
      if (!moveTowards(v, target.row(v).transpose(), F, vf, out.sphere)) still.push_back(v);
    off.swap(still);
  }
  out.fallbacks = static_cast<int>(off.size());
  relaxTowards(off, target, coarse, F, vf, out.sphere, progress);
  out.ok = !progress.cancelled();
  return out;
}

} // namespace spheremorph::core
