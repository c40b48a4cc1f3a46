#pragma once
// Matching the reduced region graphs of two models (thesis §3.2.2, equation 3.1).
#include "core/features/region_graph.h"

#include <Eigen/Core>
#include <vector>

namespace spheremorph::core {

// Options of computeRegionMatching(). Distances are in units of A's bounding-box diagonal.
struct RegionMatchOptions {
  double degreeWeight = 0.25;   // cost factor per unit of node-degree difference
  double edgeWeight = 1.0;      // cost weight of the difference of mean incident edge lengths
  double maxDistance = 0.6;     // eq. 3.1 distances above this leave a B region unmatched
  double minOverlap = 0.2;      // with an overlap matrix: share of a B region that must lie on the A region
};

// Which A region every B region matched (many B regions may match one A region).
struct RegionMatching {
  std::vector<int> matchOfB;       // #B nodes: matched A node, or -1
  std::vector<double> cost;        // #B nodes: cost of the chosen match (0 when unmatched)
  int unmatchedB = 0;              // B regions without a suitable A region (the match quality)
  int unmatchedA = 0;              // A regions no B region matched
  double matchedAreaB = 0;         // share of B's area in matched regions
};

// Equation 3.1: |centroid_i - centroid_j| * max(area_i, area_j) / min(area_i, area_j).
double regionDistance(const Eigen::Vector3d& ci, double areaI, const Eigen::Vector3d& cj, double areaJ);

// Matches every node of `b` to the A node of most similar degree and incident edges, breaking ties
// with the area-favouring distance of eq. 3.1; `bToA` (4x4) maps B's centroids into A's frame.
// `overlap` (#B x #A, optional, empty to skip) gives the share of each B region lying on each A
// region after alignment; candidates below `minOverlap` are then excluded.
RegionMatching computeRegionMatching(const RegionGraph& a, const RegionGraph& b, const Eigen::Matrix4d& bToA,
                                     const Eigen::MatrixXd& overlap, const RegionMatchOptions& options);

} // namespace spheremorph::core
