#pragma once
// Automatic alignment of model B to model A up to scale, rotation and translation (thesis §3.2,
// Algorithm 4: "perform a 3D alignment of F1 and F2").
#include "core/common/log.h"
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/features/region_graph.h"
#include "core/features/region_matching.h"
#include "core/mesh/mesh.h"

#include <Eigen/Core>
#include <string>

namespace spheremorph::core {

// Options of computeAlignment().
struct AlignmentOptions {
  int hypothesisSamples = 250;    // surface samples per model while ranking rotation hypotheses
  int hypothesisIterations = 8;   // ICP iterations per hypothesis
  int samples = 1500;             // surface samples per model in the final refinement
  int iterations = 40;            // most ICP iterations in the final refinement
  double tolerance = 1e-10;       // stop when an ICP step moves less than this (relative to A's size)
  double trim = 3.0;              // correspondences farther than trim x median are ignored
  RegionMatchOptions matching;    // region matching used for the centroid fit and the final match
  // The alignment is reported ambiguous when a pose turned at least 90° from the chosen one scores
  // within this factor of it (homer -> man: 1.029, the man upside down; cow -> triceratops: 1.19).
  double ambiguityRatio = 1.03;
  // Points that should meet (row i of guideB on row i of guideA, #pairs x 3; at least three, or
  // none): tips paired without the alignment. When the best-scoring pose fits them only turned by
  // more than guideMaxRotationDeg, the best pose within ambiguityRatio of it that fits them within
  // that is taken instead. The surface distance alone cannot tell a quadruped's front from its
  // back (bull -> triceratops: the pose turned round scored 1.9 % better).
  MatX3d guideA, guideB;
  double guideMaxRotationDeg = 45;
  LogSink log;
};

// The similarity transform x_A = scale * rotation * x_B + translation, and how well it fits.
struct AlignmentResult {
  Status status = Status::Ok;
  std::string message;
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();  // B -> A, homogeneous
  double scale = 1;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double rmsDistance = 0;        // symmetric RMS surface distance after alignment / A's diagonal
  int hypotheses = 0;            // rotation hypotheses tried
  int chosenHypothesis = -1;
  double score = 0;              // the chosen hypothesis' mean distance after its short ICP / A's diagonal
  // The best score of a hypothesis whose pose is turned more than 20° from the chosen one (0 when
  // there is none): close to `score`, surface distance alone cannot choose between the two poses.
  double runnerUpScore = 0;
  double runnerUpTurnDeg = 0;    // ... and how far that pose is turned from the chosen one
  bool ambiguous = false;        // a pose turned >= 90° scores within ambiguityRatio of the chosen one
  bool chosenByGuide = false;    // the guide points chose a pose other than the best-scoring one ...
  double guideTurnDeg = 0;       // ... turned this far from it
  bool fromRegionCentroids = false;  // the chosen start came from the matched-centroid fit
  int iterations = 0;            // ICP iterations of the final refinement
  double matchingSeconds = 0;    // time spent in region matching (every hypothesis and the final match), summed over threads
  Eigen::MatrixXd overlap;       // #B x #A reduced regions: share of each B region lying on each A region
  RegionMatching matching;       // region matching in the aligned frame (with overlap)
};

// Aligns B to A: principal-axis frames give 24 rotation hypotheses (every axis permutation and
// flip, so mirrored-axis and upside-down inputs align too); each is refined by matching the
// region graphs and fitting a similarity to the matched centroids, then by symmetric
// point-to-plane ICP on the surfaces with the scale fixed by the area ratio; the best fit wins.
AlignmentResult computeAlignment(const Mesh& a, const RegionGraph& graphA, const FeatureRegions& regionsA,
                                 const Mesh& b, const RegionGraph& graphB, const FeatureRegions& regionsB,
                                 const AlignmentOptions& options, Progress& progress);

// The angle in degrees of the rotation that best moves the points `from` onto `to` (#points x 3
// each, at least three; Umeyama 1991, no scale).
double bestFitTurnDeg(const MatX3d& from, const MatX3d& to);

// Least-squares similarity (Umeyama 1991) mapping points `from` onto `to` with weights w;
// returns the 4x4 transform. With fixedScale > 0 the scale is not estimated.
Eigen::Matrix4d fitSimilarity(const MatX3d& from, const MatX3d& to, const Eigen::VectorXd& w, double fixedScale = 0);

// Aligns B to A when vertex i of B is vertex i of A (one mesh in two poses): the rotation and
// translation that best fit B's vertices onto A's, weighted by A's vertex areas, with the scale
// fixed by the area ratio as in computeAlignment(). Returns the 4x4 transform of B's vertices.
Eigen::Matrix4d alignByIndex(const Mesh& a, const Mesh& b);

} // namespace spheremorph::core
