#include "core/merge/merged_check.h"

#include "core/merge/sphere_predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <numeric>
#include <vector>

namespace spheremorph::core {

// Independent of the construction: half-edges are matched by bucketing them on their smaller
// vertex (a counting sort, linear time), then fans, components and the Euler characteristic.
std::string mergedMeshProblem(const MatX3i& F, int vertexCount) {
  const int nf = static_cast<int>(F.rows());
  const int nh = 3 * nf;
  if (nf == 0) return "the merged mesh has no faces";
  auto from = [&](int h) { return F(h / 3, h % 3); };
  auto to = [&](int h) { return F(h / 3, (h % 3 + 1) % 3); };
  std::vector<int> degree(vertexCount, 0);
  int degenerate = 0;
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);
      if (v < 0 || v >= vertexCount) return "merged face " + std::to_string(f) + " refers to a missing vertex";
      ++degree[v];
    }
    if (F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 2) == F(f, 0)) ++degenerate;
  }
  if (degenerate) return std::to_string(degenerate) + " merged faces are degenerate (a repeated vertex)";
  const int unused = static_cast<int>(std::count(degree.begin(), degree.end(), 0));
  if (unused) return std::to_string(unused) + " merged vertices belong to no face";

  // Bucket half-edges by their smaller endpoint.
  std::vector<int> start(vertexCount + 1, 0);
  for (int h = 0; h < nh; ++h) ++start[std::min(from(h), to(h)) + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int> bucket(nh), fill(start.begin(), start.end() - 1);
  for (int h = 0; h < nh; ++h) bucket[fill[std::min(from(h), to(h))]++] = h;
  std::vector<int> twin(nh, -1);
  int boundary = 0, nonManifold = 0, misoriented = 0;
  long long edges = 0;
  for (int v = 0; v < vertexCount; ++v) {
    for (int i = start[v]; i < start[v + 1]; ++i) {
      const int h = bucket[i];
      if (twin[h] >= 0) continue;
      const int other = std::max(from(h), to(h));
      int count = 1, match = -1;
      for (int j = i + 1; j < start[v + 1]; ++j) {
        const int k = bucket[j];
        if (std::max(from(k), to(k)) != other) continue;
        ++count;
        if (from(k) == to(h) && match < 0) match = k;
        else if (from(k) == from(h)) ++misoriented;
      }
      if (count > 2) ++nonManifold;
      if (count == 1) ++boundary;
      if (match >= 0) {
        twin[h] = match;
        twin[match] = h;
        ++edges;
      } else if (count >= 2) {
        twin[h] = h;  // mark as handled
      }
    }
  }
  if (nonManifold) return "the merged mesh is not manifold (" + std::to_string(nonManifold) + " edges with more than two faces)";
  if (misoriented) return "the merged mesh is not consistently oriented (" + std::to_string(misoriented) + " edges)";
  if (boundary) return "the merged mesh is not closed (" + std::to_string(boundary) + " boundary edges)";
  // Every vertex's faces form one fan.
  std::vector<int> outgoing(vertexCount, -1);
  for (int h = 0; h < nh; ++h) outgoing[from(h)] = h;
  int fans = 0;
  for (int v = 0; v < vertexCount; ++v) {
    int h = outgoing[v], steps = 0;
    do {
      h = twin[3 * (h / 3) + (h % 3 + 2) % 3];  // the next half-edge leaving v counter-clockwise
      ++steps;
    } while (h != outgoing[v] && steps <= degree[v]);
    if (steps != degree[v]) ++fans;
  }
  if (fans) return "the merged mesh is not manifold (" + std::to_string(fans) + " vertices with several fans)";
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int h = 0; h < nh; ++h) parent[find(h / 3)] = find(twin[h] / 3);
  int components = 0;
  for (int f = 0; f < nf; ++f) components += find(f) == f;
  if (components != 1) return "the merged mesh has " + std::to_string(components) + " components";
  const long long euler = static_cast<long long>(vertexCount) - edges + nf;
  if (euler != 2) return "the merged mesh has Euler characteristic " + std::to_string(euler) + " instead of 2";
  return {};
}

namespace {

// ((p1 − p0) × (p2 − p0)) · ((q1 − q0) × (q2 − q0)) in number type NT.
template <typename NT>
NT normalAgreement(const std::array<Eigen::Vector3d, 3>& p, const std::array<Eigen::Vector3d, 3>& q) {
  auto cross = [](const std::array<Eigen::Vector3d, 3>& t) {
    std::array<NT, 3> u, v;
    for (int k = 0; k < 3; ++k) {
      u[k] = NT(t[1](k)) - NT(t[0](k));
      v[k] = NT(t[2](k)) - NT(t[0](k));
    }
    return std::array<NT, 3>{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  };
  const std::array<NT, 3> m = cross(p), n = cross(q);
  return m[0] * n[0] + m[1] * n[1] + m[2] * n[2];
}

bool collinear(const std::array<Eigen::Vector3d, 3>& t) {
  using P = CGAL::Epick::Point_3;
  return CGAL::collinear(P(t[0].x(), t[0].y(), t[0].z()), P(t[1].x(), t[1].y(), t[1].z()), P(t[2].x(), t[2].y(), t[2].z()));
}

// Exact sign of normalAgreement: interval arithmetic first, rationals where the interval holds 0.
int normalAgreementSign(const std::array<Eigen::Vector3d, 3>& p, const std::array<Eigen::Vector3d, 3>& q) {
  {
    CGAL::Protect_FPU_rounding<true> upward;
    const CGAL::Interval_nt<false> v = normalAgreement<CGAL::Interval_nt<false>>(p, q);
    if (v.inf() > 0) return 1;
    if (v.sup() < 0) return -1;
  }
  return CGAL::sign(normalAgreement<CGAL::Exact_rational>(p, q));
}

} // namespace

Corners faceCorners(const MatX3d& V, const MatX3i& F, Eigen::Index f) {
  return {Eigen::Vector3d(V.row(F(f, 0))), Eigen::Vector3d(V.row(F(f, 1))), Eigen::Vector3d(V.row(F(f, 2)))};
}

bool mergedSideSound(const Corners& p, const Corners& q) { return !collinear(p) && normalAgreementSign(p, q) > 0; }

bool mergedFaceSound(const Corners& pa, const Corners& pb, const Corners& s, const Corners& qa, const Corners& qb) {
  return sphereOrientation(s[0], s[1], s[2]) > 0 && mergedSideSound(pa, qa) && mergedSideSound(pb, qb);
}

std::string mergedFoldProblem(const MergedMesh& m, const Mesh& a, const Mesh& b) {
  int degenerate = 0, turnedA = 0, turnedB = 0, sphere = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Corners pa = faceCorners(m.VA, m.F, f), pb = faceCorners(m.VB, m.F, f), s = faceCorners(m.sphere, m.F, f);
    const Corners qa = faceCorners(a.V, a.F, m.faceA(f)), qb = faceCorners(b.V, b.F, m.faceB(f));
    if (mergedFaceSound(pa, pb, s, qa, qb)) continue;
    const bool flat = collinear(pa) || collinear(pb);  // which tests failed, for the message
    degenerate += flat ? 1 : 0;
    turnedA += !flat && normalAgreementSign(pa, qa) <= 0 ? 1 : 0;
    turnedB += !flat && normalAgreementSign(pb, qb) <= 0 ? 1 : 0;
    sphere += sphereOrientation(s[0], s[1], s[2]) <= 0 ? 1 : 0;
  }
  std::string why;
  const auto add = [&](int n, const char* what) {
    if (n) why += (why.empty() ? "" : "; ") + std::to_string(n) + what;
  };
  add(degenerate, " merged faces are degenerate at one end");
  add(turnedA, " merged faces turn against the face of A they lie over");
  add(turnedB, " merged faces turn against the face of B they lie over");
  add(sphere, " merged faces are not positively oriented on the sphere");
  return why;
}

} // namespace spheremorph::core
