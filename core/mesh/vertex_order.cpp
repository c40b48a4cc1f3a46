#include "core/mesh/vertex_order.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/property_map.h>
#include <CGAL/hilbert_sort.h>

#include <algorithm>
#include <numeric>

namespace spheremorph::core {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

} // namespace

std::vector<int> spatialVertexOrder(const MatX3d& V) {
  const int n = static_cast<int>(V.rows());
  std::vector<Point> points;
  points.reserve(n);
  for (int v = 0; v < n; ++v) points.emplace_back(V(v, 0), V(v, 1), V(v, 2));
  std::vector<std::size_t> sorted(n);
  std::iota(sorted.begin(), sorted.end(), std::size_t{0});
  using Map = CGAL::Pointer_property_map<Point>::type;
  using Traits = CGAL::Spatial_sort_traits_adapter_3<Kernel, Map>;
  CGAL::hilbert_sort(sorted.begin(), sorted.end(), Traits(CGAL::make_property_map(points)));
  return {sorted.begin(), sorted.end()};
}

Mesh reorderedMesh(const Mesh& mesh, const std::vector<int>& order) {
  const int nV = mesh.vertexCount(), nF = mesh.faceCount();
  std::vector<int> newIndex(nV);
  Mesh out;
  out.name = mesh.name;
  out.V.resize(nV, 3);
  for (int i = 0; i < nV; ++i) {
    newIndex[order[i]] = i;
    out.V.row(i) = mesh.V.row(order[i]);
  }
  std::vector<int> faces(nF);
  std::iota(faces.begin(), faces.end(), 0);
  auto smallest = [&](int f) {
    return std::min({newIndex[mesh.F(f, 0)], newIndex[mesh.F(f, 1)], newIndex[mesh.F(f, 2)]});
  };
  std::vector<int> key(nF);
  for (int f = 0; f < nF; ++f) key[f] = smallest(f);
  std::stable_sort(faces.begin(), faces.end(), [&](int a, int b) { return key[a] < key[b]; });
  out.F.resize(nF, 3);
  for (int i = 0; i < nF; ++i)
    for (int k = 0; k < 3; ++k) out.F(i, k) = newIndex[mesh.F(faces[i], k)];
  return out;
}

} // namespace spheremorph::core
