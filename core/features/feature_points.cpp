#include "core/features/feature_points.h"

#include "core/features/vertex_graph.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <tuple>

namespace spheremorph::core {

namespace {

// Vertices within `rings` edges of v (v excluded).
void kRing(const VertexGraph& g, int v, int rings, std::vector<int>& out, std::vector<int>& mark, int stamp) {
  out.clear();
  mark[v] = stamp;
  std::size_t begin = 0;
  out.push_back(v);
  for (int r = 0; r < rings; ++r) {
    const std::size_t end = out.size();
    for (std::size_t i = begin; i < end; ++i)
      for (int k = g.offset[out[i]]; k < g.offset[out[i] + 1]; ++k) {
        const int u = g.nbr[k];
        if (mark[u] != stamp) {
          mark[u] = stamp;
          out.push_back(u);
        }
      }
    begin = end;
  }
  out.erase(out.begin());
}

} // namespace

FeaturePoints computeFeaturePoints(const Mesh& mesh, const ConcavityResult& concavity,
                                   const FeaturePointOptions& options, Progress& progress) {
  FeaturePoints out;
  const int n = mesh.vertexCount();
  if (concavity.intensity.size() != n || n == 0) {
    out.status = Status::BadInput;
    out.message = "feature points need the concavity intensity of every vertex";
    return out;
  }
  progress.report(0.0, "feature points");
  const VertexGraph g = buildVertexGraph(mesh.V, mesh.F);
  const Eigen::VectorXd area = vertexAreas(mesh.V, mesh.F);
  Eigen::Vector3d centre = (mesh.V.transpose() * area) / std::max(area.sum(), 1e-300);
  const double diag = std::max(concavity.diagonal, 1e-300);
  Eigen::VectorXd far(n);
  for (int v = 0; v < n; ++v) far(v) = (mesh.V.row(v).transpose() - centre).norm() / diag;
  const Eigen::VectorXd& I = concavity.normalised;
  // Strict orders with deterministic tie-breaks: "u is more concave than v" / "more convex".
  auto moreConcave = [&](int u, int v) { return std::make_tuple(I(u), far(u), -u) > std::make_tuple(I(v), far(v), -v); };
  auto moreConvex = [&](int u, int v) { return std::make_tuple(-I(u), far(u), -u) > std::make_tuple(-I(v), far(v), -v); };

  std::vector<FeaturePoint> convex, concave;
  std::vector<int> ring, mark(n, -1);
  for (int v = 0; v < n; ++v) {
    if ((v & 2047) == 0 && progress.cancelled()) {
      out.status = Status::Cancelled;
      out.message = "cancelled";
      return out;
    }
    kRing(g, v, options.rings, ring, mark, v);
    bool isMax = I(v) >= options.minConcavity, isMin = I(v) <= options.convexTolerance;
    for (int u : ring) {
      if (isMax && moreConcave(u, v)) isMax = false;
      if (isMin && moreConvex(u, v)) isMin = false;
      if (!isMax && !isMin) break;
    }
    if (isMax) concave.push_back({v, FeaturePointKind::Concave, concavity.intensity(v), I(v)});
    if (isMin) convex.push_back({v, FeaturePointKind::Convex, concavity.intensity(v), far(v)});
  }
  // Non-maximum suppression within each kind.
  const double sep2 = options.separation * options.separation * diag * diag;
  auto suppress = [&](std::vector<FeaturePoint>& pts) {
    std::sort(pts.begin(), pts.end(), [](const FeaturePoint& x, const FeaturePoint& y) {
      return x.saliency != y.saliency ? x.saliency > y.saliency : x.vertex < y.vertex;
    });
    std::vector<FeaturePoint> kept;
    for (const FeaturePoint& p : pts) {
      bool duplicate = false;
      for (const FeaturePoint& q : kept)
        if ((mesh.V.row(p.vertex) - mesh.V.row(q.vertex)).squaredNorm() < sep2) {
          duplicate = true;
          break;
        }
      if (!duplicate) kept.push_back(p);
    }
    return kept;
  };
  out.points = suppress(convex);
  for (const FeaturePoint& p : suppress(concave)) out.points.push_back(p);
  progress.report(1.0, "feature points");
  return out;
}

FeaturePairs computeFeaturePointPairs(const Mesh& a, const FeaturePoints& pointsA, const FeatureRegions& regionsA,
                                      const Mesh& b, const FeaturePoints& pointsB, const FeatureRegions& regionsB,
                                      const RegionMatching& matching, const Eigen::Matrix4d& bToA,
                                      const PointPairingOptions& options) {
  FeaturePairs out;
  const int ka = static_cast<int>(regionsA.regions.size());
  if (static_cast<int>(regionsA.label.size()) != a.vertexCount() || static_cast<int>(regionsB.label.size()) != b.vertexCount())
    return out;
  auto toA = [&](const Eigen::Vector3d& x) { return (bToA * x.homogeneous()).head<3>().eval(); };
  // Centroid of the union of the B regions matched to each A region, in A's frame.
  std::vector<Eigen::Vector3d> groupCentroid(ka, Eigen::Vector3d::Zero());
  std::vector<double> groupArea(ka, 0.0);
  for (std::size_t j = 0; j < matching.matchOfB.size() && j < regionsB.regions.size(); ++j) {
    const int i = matching.matchOfB[j];
    if (i < 0 || i >= ka) continue;
    groupCentroid[i] += regionsB.regions[j].areaFraction * toA(regionsB.regions[j].centroid);
    groupArea[i] += regionsB.regions[j].areaFraction;
  }
  std::vector<Eigen::Vector3d> offset(ka, Eigen::Vector3d::Zero());
  for (int i = 0; i < ka; ++i)
    if (groupArea[i] > 0) offset[i] = regionsA.regions[i].centroid - groupCentroid[i] / groupArea[i];

  struct Candidate {
    double d;
    int pa, pb;
  };
  std::vector<Candidate> cands;
  const double limit = options.maxDistance * boundingBoxDiagonal(a.V);
  for (int qb = 0; qb < static_cast<int>(pointsB.points.size()); ++qb) {
    const FeaturePoint& fb = pointsB.points[qb];
    const int j = regionsB.label[fb.vertex];
    const int i = j < static_cast<int>(matching.matchOfB.size()) ? matching.matchOfB[j] : -1;
    if (i < 0 || i >= ka) continue;
    const Eigen::Vector3d pb = toA(b.V.row(fb.vertex).transpose()) + offset[i];
    for (int qa = 0; qa < static_cast<int>(pointsA.points.size()); ++qa) {
      const FeaturePoint& fa = pointsA.points[qa];
      if (regionsA.label[fa.vertex] != i) continue;
      if (options.sameKind && fa.kind != fb.kind) continue;
      const double d = (a.V.row(fa.vertex).transpose() - pb).norm();
      if (d <= limit) cands.push_back({d, qa, qb});
    }
  }
  std::sort(cands.begin(), cands.end(), [](const Candidate& x, const Candidate& y) {
    return std::tie(x.d, x.pa, x.pb) < std::tie(y.d, y.pa, y.pb);
  });
  std::vector<char> usedA(pointsA.points.size(), 0), usedB(pointsB.points.size(), 0);
  for (const Candidate& c : cands) {
    if (usedA[c.pa] || usedB[c.pb]) continue;
    usedA[c.pa] = usedB[c.pb] = 1;
    FeaturePair p;
    p.a = pointsA.points[c.pa].vertex;
    p.b = pointsB.points[c.pb].vertex;
    p.origin = PairOrigin::Auto;
    p.enabled = true;
    out.pairs.push_back(p);
  }
  std::sort(out.pairs.begin(), out.pairs.end(), [](const FeaturePair& x, const FeaturePair& y) {
    return std::tie(x.a, x.b) < std::tie(y.a, y.b);
  });
  return out;
}

} // namespace spheremorph::core
