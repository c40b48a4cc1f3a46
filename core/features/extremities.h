#pragma once
// Extremities of a surface: the tips of its protrusions (feet, tail, horns, ears), as the
// persistent maxima of the average geodesic distance (AGD, as in Hilaga et al. 2001); the
// 0-dimensional persistence of its superlevel sets ranks them, so a bump of noise does not count.
#include "core/common/progress.h"
#include "core/mesh/mesh.h"

#include <vector>

namespace spheremorph::core {

// Options of findExtremities().
struct ExtremityOptions {
  int sources = 16;             // farthest-point sources of the average geodesic distance
  // A maximum is kept when it stands this share of the largest AGD above its saddle (relative to
  // the largest value, not to the range, so that a round model's rounding noise has no tips).
  double minPersistence = 0.06;
  int maxCount = 12;            // at most this many, the most persistent first
};

// The extremities of a closed mesh, most persistent first.
struct Extremities {
  std::vector<int> vertices;           // the tips
  std::vector<double> persistence;     // per tip: height above its saddle / the largest AGD
  std::vector<std::vector<double>> geodesic;  // #tips x #tips geodesic distances / √area
};

// Average geodesic distance from `sources` farthest-point samples (heat method), its maxima ranked
// by persistence on the edge graph, and the geodesic distances between the tips kept. Polls
// `progress` between the sources; empty when cancelled.
Extremities findExtremities(const Mesh& mesh, const ExtremityOptions& options = {}, Progress& progress = nullProgress());

} // namespace spheremorph::core
