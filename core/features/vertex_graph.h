#pragma once
// The vertex–edge graph of a triangle mesh (CSR adjacency) shared by the feature stages.
#include "core/mesh/mesh.h"

#include <utility>
#include <vector>

namespace spheremorph::core {

// Undirected edge graph of a mesh: neighbours of v are nbr[offset[v] .. offset[v+1]).
struct VertexGraph {
  std::vector<int> offset;                 // #V+1
  std::vector<int> nbr;                    // 2#E neighbour vertices
  std::vector<double> length;              // 2#E Euclidean edge lengths (same order as nbr)
  std::vector<std::pair<int, int>> edges;  // #E undirected edges (a < b), sorted
  [[nodiscard]] int vertexCount() const { return static_cast<int>(offset.size()) - 1; }
};

// Builds the edge graph of faces F over the vertices V.
VertexGraph buildVertexGraph(const MatX3d& V, const MatX3i& F);

// Barycentric vertex areas: a third of the area of every incident face (#V).
Eigen::VectorXd vertexAreas(const MatX3d& V, const MatX3i& F);

// Geodesic distances along mesh edges from `source` (Dijkstra); stops early once every vertex in
// `targets` is settled when `targets` is not empty. Unreached vertices keep +infinity.
std::vector<double> edgeGeodesics(const VertexGraph& graph, int source, const std::vector<int>& targets = {});

} // namespace spheremorph::core
