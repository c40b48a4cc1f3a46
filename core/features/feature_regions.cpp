#include "core/features/feature_regions.h"

#include "core/features/vertex_graph.h"

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <map>
#include <numeric>

namespace spheremorph::core {

FeatureRegions regionsFromLabels(const Mesh& mesh, const std::vector<int>& label) {
  FeatureRegions out;
  const int n = mesh.vertexCount();
  const int k = n ? *std::max_element(label.begin(), label.end()) + 1 : 0;
  const Eigen::VectorXd area = vertexAreas(mesh.V, mesh.F);
  const double total = std::max(area.sum(), 1e-300);
  std::vector<FeatureRegion> regs(k);
  std::vector<double> regArea(k, 0.0);
  for (int v = 0; v < n; ++v) {
    FeatureRegion& r = regs[label[v]];
    r.vertices.push_back(v);
    regArea[label[v]] += area(v);
    r.centroid += area(v) * mesh.V.row(v).transpose();
  }
  for (int i = 0; i < k; ++i) {
    FeatureRegion& r = regs[i];
    r.vertexCount = static_cast<int>(r.vertices.size());
    r.areaFraction = regArea[i] / total;
    if (regArea[i] > 0) r.centroid /= regArea[i];
    else if (!r.vertices.empty()) r.centroid = mesh.V.row(r.vertices[0]).transpose();
    double best = 1e300;
    for (int v : r.vertices) {
      const double d = (mesh.V.row(v).transpose() - r.centroid).squaredNorm();
      if (d < best) {
        best = d;
        r.centroidVertex = v;
      }
    }
  }
  std::vector<int> order;
  for (int i = 0; i < k; ++i)
    if (!regs[i].vertices.empty()) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (regs[a].areaFraction != regs[b].areaFraction) return regs[a].areaFraction > regs[b].areaFraction;
    return regs[a].vertices[0] < regs[b].vertices[0];
  });
  std::vector<int> newId(k, -1);
  for (std::size_t i = 0; i < order.size(); ++i) {
    newId[order[i]] = static_cast<int>(i);
    out.regions.push_back(std::move(regs[order[i]]));
  }
  out.label.resize(n);
  for (int v = 0; v < n; ++v) out.label[v] = newId[label[v]];
  return out;
}

FeatureRegions computeFeatureRegions(const Mesh& mesh, const ConcavityResult& concavity,
                                     const FeatureRegionOptions& options, Progress& progress) {
  FeatureRegions failed;
  const int n = mesh.vertexCount();
  if (concavity.normalised.size() != n || n == 0) {
    failed.status = Status::BadInput;
    failed.message = "feature regions need the concavity intensity of every vertex";
    return failed;
  }
  progress.report(0.0, "feature regions: growth field");
  const VertexGraph g = buildVertexGraph(mesh.V, mesh.F);
  const MatX3d N = vertexNormals(mesh.V, mesh.F);
  Eigen::VectorXd height(n);
  for (int v = 0; v < n; ++v) {
    double variation = 0;
    for (int i = g.offset[v]; i < g.offset[v + 1]; ++i)
      variation = std::max(variation, 0.5 * (1.0 - N.row(v).dot(N.row(g.nbr[i]))));
    height(v) = concavity.normalised(v) + options.normalWeight * variation;
  }

  // Region growing in increasing height: every vertex joins the oldest neighbouring region; two
  // regions meeting here merge unless the younger one rose more than `persistence` above its seed.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return height(a) != height(b) ? height(a) < height(b) : a < b;
  });
  // Regions grow as disjoint sets of the vertices visited so far, each named by its seed (the
  // set's oldest vertex, whose height is the region's birth).
  boost::disjoint_sets_with_storage<> sets(static_cast<std::size_t>(n));
  std::vector<char> grown(n, 0);
  std::vector<int> seedOfSet(n);
  const auto seedOf = [&](int u) { return seedOfSet[sets.find_set(u)]; };
  std::vector<double> birth(n, 0.0);
  std::vector<int> roots;
  for (int step = 0; step < n; ++step) {
    if ((step & 4095) == 0) {
      progress.report(0.1 + 0.6 * step / n, "feature regions: growing");
      if (progress.cancelled()) {
        failed.status = Status::Cancelled;
        failed.message = "cancelled";
        return failed;
      }
    }
    const int v = order[step];
    roots.clear();
    for (int i = g.offset[v]; i < g.offset[v + 1]; ++i) {
      const int u = g.nbr[i];
      if (!grown[u]) continue;
      const int r = seedOf(u);
      if (std::find(roots.begin(), roots.end(), r) == roots.end()) roots.push_back(r);
    }
    if (roots.empty()) {
      grown[v] = 1;
      seedOfSet[v] = v;  // v is still a set of its own
      birth[v] = height(v);
      continue;
    }
    std::sort(roots.begin(), roots.end(), [&](int a, int b) {
      return birth[a] != birth[b] ? birth[a] < birth[b] : a < b;
    });
    const int oldest = roots[0];
    for (std::size_t i = 1; i < roots.size(); ++i)
      if (height(v) - birth[roots[i]] < options.persistence) {
        sets.union_set(oldest, roots[i]);
        seedOfSet[sets.find_set(oldest)] = oldest;
      }
    sets.union_set(oldest, v);
    seedOfSet[sets.find_set(v)] = oldest;
    grown[v] = 1;
  }
  std::vector<int> label(n);
  std::map<int, int> rootLabel;
  for (int v = 0; v < n; ++v) {
    const int r = seedOf(v);
    auto it = rootLabel.try_emplace(r, static_cast<int>(rootLabel.size())).first;
    label[v] = it->second;
  }

  // Merge small regions into the neighbour sharing the longest boundary, smallest first.
  progress.report(0.7, "feature regions: merging small regions");
  const Eigen::VectorXd area = vertexAreas(mesh.V, mesh.F);
  const double total = std::max(area.sum(), 1e-300);
  int k = static_cast<int>(rootLabel.size());
  std::vector<double> regArea(k, 0.0);
  for (int v = 0; v < n; ++v) regArea[label[v]] += area(v) / total;
  std::vector<std::map<int, double>> boundary(k);
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const auto [a, b] = g.edges[e];
    const int la = label[a], lb = label[b];
    if (la == lb) continue;
    const double len = (mesh.V.row(a) - mesh.V.row(b)).norm();
    boundary[la][lb] += len;
    boundary[lb][la] += len;
  }
  boost::disjoint_sets_with_storage<> mergedInto(static_cast<std::size_t>(k));
  std::vector<char> alive(k, 1), isolated(k, 0);
  for (;;) {
    int smallest = -1;
    for (int i = 0; i < k; ++i)
      if (alive[i] && !isolated[i] && (smallest < 0 || regArea[i] < regArea[smallest])) smallest = i;
    if (smallest < 0 || regArea[smallest] >= options.minAreaFraction) break;
    int into = -1;
    double longest = -1;
    for (const auto& [nb, len] : boundary[smallest])
      if (len > longest || (len == longest && nb < into)) {
        longest = len;
        into = nb;
      }
    if (into < 0) {  // a separate connected component: leave it alone
      isolated[smallest] = 1;
      continue;
    }
    alive[smallest] = 0;
    mergedInto.union_set(smallest, into);
    regArea[into] += regArea[smallest];
    for (const auto& [nb, len] : boundary[smallest]) {
      boundary[nb].erase(smallest);
      if (nb == into) continue;
      boundary[into][nb] += len;
      boundary[nb][into] += len;
    }
    boundary[smallest].clear();
  }
  for (int v = 0; v < n; ++v) label[v] = mergedInto.find_set(label[v]);
  std::map<int, int> compact;
  for (int v = 0; v < n; ++v) label[v] = compact.try_emplace(label[v], static_cast<int>(compact.size())).first->second;

  FeatureRegions out = regionsFromLabels(mesh, label);
  out.height = height;
  progress.report(1.0, "feature regions");
  return out;
}

} // namespace spheremorph::core
