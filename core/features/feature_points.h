#pragma once
// Feature points: local extrema of the concavity intensity, de-noised and de-duplicated, and their
// pairing inside matched regions (thesis §3.2.3, Definition 2).
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/features/concavity.h"
#include "core/features/feature_pairs.h"
#include "core/features/feature_regions.h"
#include "core/features/region_matching.h"
#include "core/mesh/mesh.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace spheremorph::core {

// Options of computeFeaturePoints(). Lengths are fractions of the bounding-box diagonal.
struct FeaturePointOptions {
  int rings = 2;                  // an extremum must win over its whole k-ring (removes local noise)
  double minConcavity = 0.01;     // concave maxima shallower than this are noise
  double convexTolerance = 0.002; // convex minima must lie this close to the hull
  double separation = 0.05;       // points of one kind closer than this are duplicates (the less salient goes)
};

// Whether a feature point is a maximum convexity (on or near the hull) or a maximum concavity.
enum class FeaturePointKind { Convex, Concave };

// One feature point.
struct FeaturePoint {
  int vertex = -1;
  FeaturePointKind kind = FeaturePointKind::Convex;
  double intensity = 0;   // I(V)
  double saliency = 0;    // ranking used for de-duplication (concave: I/diag, convex: distance from centre/diag)
};

// The feature point set of one model.
struct FeaturePoints {
  Status status = Status::Ok;
  std::string message;
  std::vector<FeaturePoint> points;  // by decreasing saliency within each kind, convex first
};

// Finds vertices where I(V) has a local extremum over its k-ring (hull vertices included, ties
// broken towards the vertex farthest from the centre, then the smallest index), drops noise and
// suppresses near-duplicates of more salient points.
FeaturePoints computeFeaturePoints(const Mesh& mesh, const ConcavityResult& concavity,
                                   const FeaturePointOptions& options, Progress& progress);

// Options of computeFeaturePointPairs().
struct PointPairingOptions {
  double maxDistance = 0.08;  // farther candidates (fraction of A's diagonal) are not paired
  bool sameKind = true;       // pair convex with convex and concave with concave only
};

// Pairs the feature points of B with those of A inside matched regions (§3.2.3): B is mapped by
// `bToA`, each group of B regions matched to one A region is translated so the centroids coincide,
// then the closest pairs are taken greedily, one to one. Pairs come out with origin Auto.
FeaturePairs computeFeaturePointPairs(const Mesh& a, const FeaturePoints& pointsA, const FeatureRegions& regionsA,
                                      const Mesh& b, const FeaturePoints& pointsB, const FeatureRegions& regionsB,
                                      const RegionMatching& matching, const Eigen::Matrix4d& bToA,
                                      const PointPairingOptions& options);

} // namespace spheremorph::core
