#pragma once
// Region connectivity graph and its reduction (thesis §3.2.2, Figures 3.2, 3.3 and 3.6).
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/features/feature_regions.h"
#include "core/mesh/mesh.h"

#include <string>
#include <vector>

namespace spheremorph::core {

// A node of a region graph: one feature region.
struct RegionNode {
  double areaFraction = 0;
  int vertexCount = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  int centroidVertex = -1;
  int degree = 0;
};

// An edge between two adjacent regions.
struct RegionEdge {
  int a = -1, b = -1;        // node indices, a < b
  double geodesic = 0;       // surface distance between the regions' centroid vertices (Dijkstra)
  double boundaryLength = 0; // length of the mesh edges separating the two regions
};

// An undirected weighted graph over the feature regions of one model.
struct RegionGraph {
  std::vector<RegionNode> nodes;
  std::vector<RegionEdge> edges;
  double diagonal = 0;  // bounding-box diagonal of the model (the graph's length unit)
  // Indices of the nodes adjacent to `node`, ascending.
  [[nodiscard]] std::vector<int> neighbours(int node) const;
};

// Options of computeRegionGraph().
struct RegionGraphOptions {
  double minSignificantArea = 0.03;  // regions below this area share are merged into the nearest neighbour
  double dropFactor = 1.5;           // edges longer than this times the median edge are dropped...
                                     // ...unless needed to keep the graph connected (minimum spanning tree)
};

// The full and the reduced graph of a model, with the reduced regions.
struct RegionGraphResult {
  Status status = Status::Ok;
  std::string message;
  RegionGraph full;               // one node per input region
  RegionGraph reduced;            // after merging insignificant regions and dropping long edges
  FeatureRegions reducedRegions;  // the vertex partition matching `reduced` (same node order)
  std::vector<int> reducedOf;     // input region -> reduced node
};

// Builds the adjacency graph of `regions` with Boost Graph (edge weight: geodesic distance between
// region centroids) and reduces it to few regions that each cover a real part of the model.
RegionGraphResult computeRegionGraph(const Mesh& mesh, const FeatureRegions& regions,
                                     const RegionGraphOptions& options, Progress& progress);

} // namespace spheremorph::core
