#pragma once
// Feature regions: region growing on concavity intensity and normal variation (thesis §3.2.1).
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/features/concavity.h"
#include "core/mesh/mesh.h"

#include <string>
#include <vector>

namespace spheremorph::core {

// Options of computeFeatureRegions(). Heights are in units of the bounding-box diagonal.
struct FeatureRegionOptions {
  double normalWeight = 0.05;      // weight of the normal variation (1-cos)/2 against I(V)/diagonal
  double persistence = 0.003;      // two growing regions meeting below this barrier height merge
  double minAreaFraction = 0.01;   // regions smaller than this share of the area are merged
};

// One feature region: a connected set of vertices.
struct FeatureRegion {
  std::vector<int> vertices;       // sorted vertex indices
  double areaFraction = 0;         // share of the total surface area (barycentric vertex areas)
  int vertexCount = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // area-weighted mean position
  int centroidVertex = -1;         // region vertex closest to the centroid (geodesic source)
};

// A partition of the vertices into feature regions.
struct FeatureRegions {
  Status status = Status::Ok;
  std::string message;
  std::vector<int> label;              // #V region index of every vertex
  std::vector<FeatureRegion> regions;  // ordered by decreasing area
  Eigen::VectorXd height;              // #V growth field: I/diagonal + normalWeight * variation
};

// Grows regions from the minima of the growth field in increasing height order (a watershed):
// regions meeting across a barrier lower than `persistence` above the younger one's seed merge,
// concave creases and rapid normal changes separate them; small regions then join the neighbour
// they share the longest boundary with.
FeatureRegions computeFeatureRegions(const Mesh& mesh, const ConcavityResult& concavity,
                                     const FeatureRegionOptions& options, Progress& progress);

// Rebuilds the per-region records (vertices, area fraction, centroid) from a vertex labelling
// whose labels are 0..k-1; regions are renumbered by decreasing area (ties: smallest vertex).
FeatureRegions regionsFromLabels(const Mesh& mesh, const std::vector<int>& label);

} // namespace spheremorph::core
