#include "core/merge/sphere_predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace spheremorph::core {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
} // namespace

int sphereOrientation(const double* a, const double* b, const double* c) {
  static const Point origin(0.0, 0.0, 0.0);
  return static_cast<int>(CGAL::orientation(origin, Point(a[0], a[1], a[2]), Point(b[0], b[1], b[2]),
                                            Point(c[0], c[1], c[2])));
}

} // namespace spheremorph::core
