#pragma once
// Pairs of extremities between two models without trusting their poses: the largest assignment
// whose geodesic distances agree (articulation keeps them nearly) and whose triples keep their
// handedness (which tells a left foot from a right one, where the distances cannot).
#include "core/features/extremities.h"
#include "core/features/feature_pairs.h"
#include "core/mesh/mesh.h"

namespace spheremorph::core {

// Options of pairExtremities().
struct ExtremityPairingOptions {
  double maxGeodesicMismatch = 0.5;  // |g_A − s·g_B| / mean(g_A, s·g_B) allowed between any two pairs (g / √area)
  // B's distances are compared scaled by s = scaleRatio^k, |k| <= scaleSteps, and the scale with
  // the largest, then best-agreeing assignment is kept: limbs' proportions differ between species.
  // At s = 1 the bull's horns (0.53 apart) and the triceratops' (0.31) could not pair, and the
  // bull's head then paired with the triceratops' tail; the right assignment's mismatches all had
  // one sign (mean 0.21).
  double scaleRatio = 1.08;
  int scaleSteps = 6;
  double minOrientation = 0.2;       // a triple's handedness counts when |sin| of its solid angle is at least this at both ends
  long maxNodes = 5'000'000;         // bound of the search per scale (the best assignment found so far is kept)
  // The pairs are trusted only when the rotation that best fits them, B aligned to A, turns by at
  // most this (degrees): a tip assignment that turns the model round contradicts the alignment
  // (camel -> bear_bis: 179°, the camel's head on the bear's paw; the ground-truth pairs: 4–13°).
  // Fewer than three pairs fix no rotation and are not trusted either.
  double maxRotationDeg = 45;
  // With at least this many pairs (and fewer than three manual ones) the pairs guide the alignment
  // (AlignmentOptions::guideA): among poses that fit the surfaces about as well, the one they fit.
  int minGuidePairs = 4;
};

// The largest one-to-one assignment of A's extremities to B's such that every two pairs agree in
// geodesic distance and every triple of pairs has the same handedness about each model's vertex
// centroid (where it is clear at both ends); among the largest, the one whose distances agree best.
// Depth-first search over A's tips in order. Pairs come out with origin Auto, named "extremity".
FeaturePairs pairExtremities(const Mesh& a, const Extremities& ea, const Mesh& b, const Extremities& eb,
                             const ExtremityPairingOptions& options = {});

// The angle in degrees of the rotation that best fits the pairs' B vertices, mapped by `bToA`
// (4 x 4), onto their A vertices (Eigen::umeyama, no scale); 180 with fewer than three pairs.
double pairRotationDeg(const Mesh& a, const Mesh& b, const FeaturePairs& pairs, const Eigen::Matrix4d& bToA);

} // namespace spheremorph::core
