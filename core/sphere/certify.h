#pragma once
// Exact certification of a spherical map: every triangle must keep its orientation.
#include "core/mesh/mesh.h"

namespace spheremorph::core {

// What certifySphereMap() found. A map is valid when flipped == 0, degenerate == 0, degree == 1.
struct SphereCertificate {
  int flipped = 0;      // faces with orientation(ORIGIN, a, b, c) NEGATIVE (exact predicate)
  int degenerate = 0;   // faces with orientation COPLANAR (zero area), or non-finite/non-unit rows
  double minDet = 0;    // smallest det[a b c] in double arithmetic
  int degree = 0;       // how many times the faces cover the sphere (total area / 4π, rounded)
  // True when the map is a fold-free, non-degenerate bijection onto the sphere.
  [[nodiscard]] bool valid() const { return flipped == 0 && degenerate == 0 && degree == 1; }
};

// Checks every face of `sphere` (#V x 3 unit vectors) with CGAL's exact orientation predicate
// (thesis eq. 2.5 without margin) and counts how often the faces cover the sphere; all positive
// faces covering it once mean the map is a homeomorphism.
SphereCertificate certifySphereMap(const MatX3d& sphere, const MatX3i& F);

} // namespace spheremorph::core
