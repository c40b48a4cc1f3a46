#include "core/features/extremities.h"

#include "core/features/vertex_graph.h"
#include "core/mesh/cgal_surface_mesh.h"

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace spheremorph::core {

namespace {

// Geodesic distances from one vertex at a time by the heat method (CGAL, on the intrinsic
// Delaunay triangulation, factorised once): edge paths overestimate distances by up to 8 % with
// the direction, enough to give a round ball a dozen false tips.
class HeatGeodesics {
public:
  explicit HeatGeodesics(const Mesh& mesh)
      : sm_(toCgalSurfaceMesh(mesh.V, mesh.F)), heat_(sm_), distance_(sm_.add_property_map<Vertex, double>("v:heat_distance", 0).first) {}
  // Distances from vertex `source` to every vertex.
  std::vector<double> from(int source) {
    heat_.clear_sources();
    heat_.add_source(Vertex(static_cast<CgalSurfaceMesh::size_type>(source)));
    heat_.estimate_geodesic_distances(distance_);
    std::vector<double> d(sm_.number_of_vertices());
    for (Vertex v : sm_.vertices()) d[v.idx()] = distance_[v];
    return d;
  }

private:
  using Vertex = CgalSurfaceMesh::Vertex_index;
  CgalSurfaceMesh sm_;
  CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<CgalSurfaceMesh, CGAL::Heat_method_3::Intrinsic_Delaunay> heat_;
  CgalSurfaceMesh::Property_map<Vertex, double> distance_;
};

// The average geodesic distance of every vertex from `count` farthest-point samples (the first
// is vertex 0), each weighted by the area closest to it (vertex areas `area`), so that the
// samples' uneven spacing does not make bumps of its own; empty when cancelled.
std::vector<double> averageGeodesic(HeatGeodesics& geodesics, const Eigen::VectorXd& area, int count, Progress& progress) {
  const auto n = static_cast<std::size_t>(area.size());
  std::vector<double> nearest(n, INFINITY);
  std::vector<int> owner(n, 0);
  std::vector<std::vector<float>> distance;
  int source = 0;
  for (int s = 0; s < count; ++s) {
    if (progress.cancelled()) return {};
    progress.report(static_cast<double>(s) / count, "extremities");
    const std::vector<double> d = geodesics.from(source);
    distance.emplace_back(d.begin(), d.end());
    for (std::size_t v = 0; v < n; ++v)
      if (d[v] < nearest[v]) nearest[v] = d[v], owner[v] = s;
    source = static_cast<int>(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
  }
  std::vector<double> weight(static_cast<std::size_t>(count), 0.0), agd(n, 0.0);
  for (std::size_t v = 0; v < n; ++v) weight[static_cast<std::size_t>(owner[v])] += area(static_cast<Eigen::Index>(v));
  const double total = area.sum();
  for (std::size_t s = 0; s < distance.size(); ++s)
    for (std::size_t v = 0; v < n; ++v) agd[v] += weight[s] / total * distance[s][v];
  return agd;
}

int root(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x) x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
  return x;
}

// A maximum of f and the value at which its superlevel component merged into an older one.
struct Peak {
  int vertex;
  double birth, death;
};

// The maxima of f on the graph with their deaths (0-dimensional persistence of the superlevel
// sets, vertices swept from the highest down; the older component survives a merge). A maximum
// that never merges (the global one) dies at min f.
std::vector<Peak> persistentMaxima(const VertexGraph& g, const std::vector<double>& f) {
  const int n = g.vertexCount();
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return f[static_cast<std::size_t>(a)] != f[static_cast<std::size_t>(b)] ? f[static_cast<std::size_t>(a)] > f[static_cast<std::size_t>(b)] : a < b; });
  const double lowest = n > 0 ? f[static_cast<std::size_t>(order.back())] : 0.0;
  std::vector<int> parent(static_cast<std::size_t>(n), -1), peakOf(static_cast<std::size_t>(n), -1);
  std::vector<Peak> peaks;
  std::vector<int> roots;
  for (int v : order) {
    roots.clear();
    for (int k = g.offset[static_cast<std::size_t>(v)]; k < g.offset[static_cast<std::size_t>(v) + 1]; ++k) {
      const int u = g.nbr[static_cast<std::size_t>(k)];
      if (parent[static_cast<std::size_t>(u)] < 0) continue;
      const int r = root(parent, u);
      if (std::find(roots.begin(), roots.end(), r) == roots.end()) roots.push_back(r);
    }
    const double fv = f[static_cast<std::size_t>(v)];
    if (roots.empty()) {
      parent[static_cast<std::size_t>(v)] = v;
      peakOf[static_cast<std::size_t>(v)] = static_cast<int>(peaks.size());
      peaks.push_back({v, fv, lowest});
      continue;
    }
    const auto older = [&](int a, int b) {
      const Peak& pa = peaks[static_cast<std::size_t>(peakOf[static_cast<std::size_t>(a)])];
      const Peak& pb = peaks[static_cast<std::size_t>(peakOf[static_cast<std::size_t>(b)])];
      return pa.birth != pb.birth ? pa.birth > pb.birth : pa.vertex < pb.vertex;
    };
    std::sort(roots.begin(), roots.end(), older);
    for (std::size_t i = 1; i < roots.size(); ++i) {
      peaks[static_cast<std::size_t>(peakOf[static_cast<std::size_t>(roots[i])])].death = fv;
      parent[static_cast<std::size_t>(roots[i])] = roots[0];
    }
    parent[static_cast<std::size_t>(v)] = roots[0];
  }
  return peaks;
}

} // namespace

Extremities findExtremities(const Mesh& mesh, const ExtremityOptions& options, Progress& progress) {
  Extremities out;
  if (mesh.vertexCount() == 0) return out;
  const VertexGraph g = buildVertexGraph(mesh.V, mesh.F);
  HeatGeodesics geodesics(mesh);
  const std::vector<double> agd = averageGeodesic(geodesics, vertexAreas(mesh.V, mesh.F), std::max(1, options.sources), progress);
  // (Cancelled, or the heat method failed on a degenerate triangulation: no tips, so the automatic
  // pairs fall back to the feature points.)
  if (agd.empty() || !std::all_of(agd.begin(), agd.end(), [](double x) { return std::isfinite(x); })) return out;
  const double top = *std::max_element(agd.begin(), agd.end());
  if (!(top > 0)) return out;
  std::vector<Peak> peaks = persistentMaxima(g, agd);
  std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) {
    return a.birth - a.death != b.birth - b.death ? a.birth - a.death > b.birth - b.death : a.vertex < b.vertex;
  });
  for (const Peak& p : peaks) {
    if (static_cast<int>(out.vertices.size()) >= options.maxCount || (p.birth - p.death) / top < options.minPersistence) break;
    out.vertices.push_back(p.vertex);
    out.persistence.push_back((p.birth - p.death) / top);
  }
  const double scale = std::sqrt(faceAreas(mesh.V, mesh.F).sum());
  for (int v : out.vertices) {
    const std::vector<double> d = geodesics.from(v);
    std::vector<double> row;
    for (int u : out.vertices) row.push_back(d[static_cast<std::size_t>(u)] / scale);
    out.geodesic.push_back(std::move(row));
  }
  return out;
}

} // namespace spheremorph::core
