#include "core/features/region_graph.h"

#include "core/features/vertex_graph.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/kruskal_min_spanning_tree.hpp>
#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace spheremorph::core {

std::vector<int> RegionGraph::neighbours(int node) const {
  std::vector<int> out;
  for (const RegionEdge& e : edges) {
    if (e.a == node) out.push_back(e.b);
    if (e.b == node) out.push_back(e.a);
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

using BoostGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                         boost::property<boost::edge_weight_t, double>>;

// Adjacency graph of a labelled mesh with geodesic centroid distances.
RegionGraph buildGraph(const FeatureRegions& regions, const MatX3d& V, const VertexGraph& g) {
  RegionGraph graph;
  graph.diagonal = boundingBoxDiagonal(V);
  const int k = static_cast<int>(regions.regions.size());
  for (const FeatureRegion& r : regions.regions)
    graph.nodes.push_back({r.areaFraction, r.vertexCount, r.centroid, r.centroidVertex, 0});
  std::map<std::pair<int, int>, double> boundary;
  for (const auto& [a, b] : g.edges) {
    const int la = regions.label[a], lb = regions.label[b];
    if (la != lb) boundary[{std::min(la, lb), std::max(la, lb)}] += (V.row(a) - V.row(b)).norm();
  }
  std::vector<std::vector<int>> adj(k);
  for (const auto& [key, len] : boundary) {
    adj[key.first].push_back(key.second);
    adj[key.second].push_back(key.first);
  }
  std::vector<std::vector<double>> dist(k);
  for (int i = 0; i < k; ++i) {
    if (adj[i].empty()) continue;
    std::vector<int> targets;
    for (int j : adj[i])
      if (j > i) targets.push_back(graph.nodes[j].centroidVertex);
    if (targets.empty()) continue;
    const std::vector<double> d = edgeGeodesics(g, graph.nodes[i].centroidVertex, targets);
    for (int j : adj[i])
      if (j > i) {
        RegionEdge e;
        e.a = i;
        e.b = j;
        e.geodesic = d[graph.nodes[j].centroidVertex];
        e.boundaryLength = boundary[{i, j}];
        graph.edges.push_back(e);
      }
  }
  std::sort(graph.edges.begin(), graph.edges.end(),
            [](const RegionEdge& x, const RegionEdge& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
  for (const RegionEdge& e : graph.edges) {
    ++graph.nodes[e.a].degree;
    ++graph.nodes[e.b].degree;
  }
  return graph;
}

} // namespace

RegionGraphResult computeRegionGraph(const Mesh& mesh, const FeatureRegions& regions,
                                     const RegionGraphOptions& options, Progress& progress) {
  RegionGraphResult r;
  const int k = static_cast<int>(regions.regions.size());
  if (static_cast<int>(regions.label.size()) != mesh.vertexCount() || k == 0) {
    r.status = Status::BadInput;
    r.message = "the region graph needs a region label for every vertex";
    return r;
  }
  progress.report(0.0, "region graph");
  const VertexGraph g = buildVertexGraph(mesh.V, mesh.F);
  r.full = buildGraph(regions, mesh.V, g);
  if (progress.cancelled()) {
    r.status = Status::Cancelled;
    r.message = "cancelled";
    return r;
  }

  // Merge insignificant regions, smallest first, into the neighbour with the nearest centroid.
  progress.report(0.4, "region graph: merging insignificant regions");
  boost::disjoint_sets_with_storage<> mergedInto(static_cast<std::size_t>(k));
  std::vector<double> area(k);
  std::vector<std::map<int, double>> adj(k);
  for (int i = 0; i < k; ++i) area[i] = r.full.nodes[i].areaFraction;
  for (const RegionEdge& e : r.full.edges) {
    adj[e.a][e.b] = e.geodesic;
    adj[e.b][e.a] = e.geodesic;
  }
  std::vector<char> alive(k, 1);
  for (;;) {
    int smallest = -1;
    for (int i = 0; i < k; ++i)
      if (alive[i] && !adj[i].empty() && area[i] < options.minSignificantArea &&
          (smallest < 0 || area[i] < area[smallest]))
        smallest = i;
    if (smallest < 0) break;
    int into = -1;
    double nearest = 0;
    for (const auto& [nb, d] : adj[smallest])
      if (into < 0 || d < nearest) {
        into = nb;
        nearest = d;
      }
    alive[smallest] = 0;
    mergedInto.union_set(smallest, into);
    // cppcheck-suppress negativeContainerIndex ; a region always has a neighbour here, so into >= 0
    area[into] += area[smallest];
    for (const auto& [nb, d] : adj[smallest]) {
      adj[nb].erase(smallest);
      if (nb == into) continue;
      // The merged region's distance to nb: keep the shorter of the two known paths.
      const double via = std::min(d + nearest, adj[into].count(nb) ? adj[into][nb] : 1e300);
      adj[into][nb] = via;
      adj[nb][into] = via;
    }
    adj[smallest].clear();
  }
  std::vector<int> label(mesh.vertexCount());
  std::map<int, int> compact;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    label[v] = compact.try_emplace(mergedInto.find_set(regions.label[v]), static_cast<int>(compact.size())).first->second;
  r.reducedRegions = regionsFromLabels(mesh, label);
  r.reducedRegions.height = regions.height;
  r.reducedOf.assign(k, -1);
  for (int i = 0; i < k; ++i) {
    const int v = regions.regions[i].vertices.front();
    r.reducedOf[i] = r.reducedRegions.label[v];
  }
  if (progress.cancelled()) {
    r.status = Status::Cancelled;
    r.message = "cancelled";
    return r;
  }
  progress.report(0.6, "region graph: reduced graph");
  RegionGraph merged = buildGraph(r.reducedRegions, mesh.V, g);

  // Drop long edges, keeping a minimum spanning tree so the graph stays connected.
  std::set<std::pair<int, int>> keep;
  if (!merged.edges.empty()) {
    std::vector<double> lengths;
    for (const RegionEdge& e : merged.edges) lengths.push_back(e.geodesic);
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    const double limit = options.dropFactor * lengths[lengths.size() / 2];
    BoostGraph bg(merged.nodes.size());
    for (const RegionEdge& e : merged.edges) {
      boost::add_edge(e.a, e.b, e.geodesic, bg);
      if (e.geodesic <= limit) keep.insert({e.a, e.b});
    }
    std::vector<boost::graph_traits<BoostGraph>::edge_descriptor> tree;
    boost::kruskal_minimum_spanning_tree(bg, std::back_inserter(tree));
    for (const auto& e : tree) {
      const int a = static_cast<int>(boost::source(e, bg)), b = static_cast<int>(boost::target(e, bg));
      keep.insert({std::min(a, b), std::max(a, b)});
    }
  }
  r.reduced = merged;
  r.reduced.edges.clear();
  for (RegionNode& n : r.reduced.nodes) n.degree = 0;
  for (const RegionEdge& e : merged.edges)
    if (keep.count({e.a, e.b})) {
      r.reduced.edges.push_back(e);
      ++r.reduced.nodes[e.a].degree;
      ++r.reduced.nodes[e.b].degree;
    }
  progress.report(1.0, "region graph");
  return r;
}

} // namespace spheremorph::core
