#pragma once
// Extremities of a surface: the tips of its protrusions (feet, tail, horns, ears), as the
// persistent maxima of the average geodesic distance (AGD, as in Hilaga et al. 2001); the
// 0-dimensional persistence of its superlevel sets ranks them, so a bump of noise does not count.
#include "core/mesh/mesh.h"

#include <vector>

namespace spheremorph::core {

// Options of findExtremities().
struct ExtremityOptions {
  int sources = 16;             // farthest-point sources of the average geodesic distance
  double minPersistence = 0.05; // a maximum is kept when it stands this share of the AGD range above its saddle
  int maxCount = 12;            // at most this many, the most persistent first
};

// The extremities of a closed mesh, most persistent first.
struct Extremities {
  std::vector<int> vertices;           // the tips
  std::vector<double> persistence;     // per tip: height above its saddle / AGD range (the highest tip: 1)
  std::vector<std::vector<double>> geodesic;  // #tips x #tips edge-path distances / √area
};

// Average geodesic distance from `sources` farthest-point samples (edge paths), its maxima ranked
// by persistence, and the geodesic distances between the tips kept.
Extremities findExtremities(const Mesh& mesh, const ExtremityOptions& options = {});

} // namespace spheremorph::core
