#pragma once
// The single entry of the feature-based variant (thesis §3.2, Algorithm 4) for the morph command
// and the GUI. It is split in two, around the sphere mapping:
//   (a) computeFeatureCorrespondence(A, B): before mapping. Concavity, regions, reduced graphs and
//       feature points of both models; automatic alignment of B to A (bTransform); feature pairs
//       (automatic ones from matched regions plus the given manual ones).
//   (b) computeFeatureCorrespondenceMap(B's faces, A's map, B's map, pairs): after mapping both
//       models independently. Re-optimises B's map towards A's for the enabled pairs (§3.2.4).
// The pairs are plain data between (a) and (b): the GUI may edit them and rerun only (b).
#include "core/common/json.h"
#include "core/common/log.h"
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/features/alignment.h"
#include "core/features/concavity.h"
#include "core/features/extremity_pairs.h"
#include "core/features/feature_map.h"
#include "core/features/feature_pairs.h"
#include "core/features/feature_points.h"
#include "core/features/feature_regions.h"
#include "core/features/region_graph.h"
#include "core/mesh/mesh.h"

#include <Eigen/Core>
#include <string>

namespace spheremorph::core {

// Options of the per-model analysis (steps 1–3 and 6 of the pipeline).
struct FeatureAnalysisOptions {
  ConcavityOptions concavity;
  FeatureRegionOptions regions;
  RegionGraphOptions graph;
  FeaturePointOptions points;
  ExtremityOptions extremities;
};

// Everything the feature stage knows about one model.
struct FeatureAnalysis {
  Status status = Status::Ok;
  std::string message;
  ConcavityResult concavity;
  FeatureRegions regions;        // before graph reduction
  RegionGraphResult graph;       // full and reduced graphs; graph.reducedRegions is what is matched
  FeaturePoints points;
  Extremities extremities;       // the tips of the model's protrusions
  double concavitySeconds = 0, regionSeconds = 0, graphSeconds = 0, pointSeconds = 0, extremitySeconds = 0;
};

// Concavity intensity, feature regions, the reduced region graph, the feature points and the
// extremities of a mesh.
FeatureAnalysis computeFeatureAnalysis(const Mesh& mesh, const FeatureAnalysisOptions& options, Progress& progress);

// The analysis as JSON: hull, concavity range, regions (reduced, with area, vertex count,
// centroid, degree), graph edges, feature points (vertex, kind, intensity, position), extremities
// (vertex, persistence, position), timings.
Json featureAnalysisJson(const FeatureAnalysis& analysis, const Mesh& mesh);

// Options of the feature correspondence.
struct FeatureCorrespondenceOptions {
  double epsilonDeg = 0.5;     // (b): per-edge arc freedom in degrees (eq. 3.3)
  bool autoPairs = true;       // (a): pair automatically
  AutoPairMethod pairMethod = AutoPairMethod::Extremities;  // (a): ... extremities, or the thesis's feature points
  bool align = true;           // (a): align B to A (otherwise bTransform is the identity)
  FeaturePairs manualPairs;    // (a): pairs given by the user, listed before the automatic ones
  FeatureAnalysisOptions analysis;
  AlignmentOptions alignment;
  PointPairingOptions pairing;                // (a): of the feature points
  ExtremityPairingOptions extremityPairing;   // (a): of the extremities
  FeatureMapOptions map;       // (b): its epsilonDeg is replaced by epsilonDeg above
  LogSink log;
};

// What (a) found. `report` keys: regions {a, b}, regions_full {a, b}, matched_regions,
// unmatched_regions_a, unmatched_regions_b, feature_points {a, b}, extremities {a, b},
// pairs {method (the one used), extremity_rotation_deg, extremities_rejected (the extremity pairs
// contradicted the alignment: the feature points were paired instead), auto, manual, enabled},
// alignment {transform (row-major 4x4), scale, rms_distance, hypotheses, chosen_hypothesis, score,
// runner_up_score, runner_up_turn_deg, ambiguous (see AlignmentResult), from_region_centroids,
// chosen_by_pairs, pairs_turn_deg (the pose the pairs chose, see AlignmentOptions::guideA)},
// seconds {concavity, regions, graph, points, extremities, alignment, pairing}.
struct FeatureCorrespondenceResult {
  Status status = Status::Ok;
  std::string message;
  Eigen::Matrix4d bTransform = Eigen::Matrix4d::Identity();  // maps B's vertices into A's frame
  FeaturePairs pairs;          // manual pairs first, then automatic ones
  Json report = Json::object();
  FeatureAnalysis analysisA, analysisB;
  AlignmentResult alignment;
};

// (a) Before mapping: analyses both meshes, aligns B to A and pairs their feature points.
FeatureCorrespondenceResult computeFeatureCorrespondence(const Mesh& a, const Mesh& b,
                                                         const FeatureCorrespondenceOptions& options, Progress& progress);

// (a) from analyses computed before (computeFeatureAnalysis() of a and of b, e.g. kept by the
// pipeline per model): aligns B to A and pairs their feature points.
FeatureCorrespondenceResult computeFeatureCorrespondence(const Mesh& a, const FeatureAnalysis& analysisA, const Mesh& b,
                                                         const FeatureAnalysis& analysisB,
                                                         const FeatureCorrespondenceOptions& options, Progress& progress);

// (b) After mapping: optimises B's map (sphereB, #VB x 3) towards A's (sphereA, #VA x 3) for the
// enabled pairs, with epsilon = options.epsilonDeg; see computeFeatureMap().
FeatureMapResult computeFeatureCorrespondenceMap(const MatX3i& FB, const MatX3d& sphereA, const MatX3d& sphereB,
                                                 const FeaturePairs& pairs, const FeatureCorrespondenceOptions& options,
                                                 Progress& progress);

// The report of (b): epsilon_deg, pairs_used, mean/max_angle_before_deg, mean/max_angle_rotated_deg
// (after the free rotation), mean/max_angle_after_deg, solver, objective, iterations, converged, flipped, degenerate, max_edge_change_deg, unreachable_manual_pairs
// [{a, b, name, angle_deg}], seconds, message.
Json featureMapReportJson(const FeatureMapResult& result, const FeaturePairs& pairs, double epsilonDeg);

} // namespace spheremorph::core
