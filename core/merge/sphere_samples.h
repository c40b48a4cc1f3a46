#pragma once
// Spherical triangulations whose sphere map is known exactly (the central projection of a convex
// mesh around the origin), for tests and benchmarks of the overlay.
#include "core/mesh/mesh.h"

#include <Eigen/Core>

namespace spheremorph::core {

// Convex hull (CGAL) of n random unit vectors drawn from `seed`; vertices are the points, faces
// outward. Its vertices are also a valid sphere map of it.
Mesh makeRandomSphereHull(int n, unsigned seed);

// Convex hull (CGAL) of the given points (which must surround the origin), faces outward.
Mesh makeConvexHull(const MatX3d& points);

// A latitude/longitude sphere with poles at (0,0,±1), `rings` bands and `segments` meridians;
// quads are split into two triangles. Angles that are multiples of 90° get exact coordinates, so
// poles, the equator and the meridians at 0°, 90°, 180°, 270° lie exactly on the planes of an
// octahedron's edges.
Mesh makeUvSphere(int rings, int segments);

// A rotation matrix from an axis (any length) and an angle in radians.
Eigen::Matrix3d rotationMatrix(const Eigen::Vector3d& axis, double angle);

// A copy of `mesh` with every vertex multiplied by R (normals and tangents too).
Mesh rotatedMesh(const Mesh& mesh, const Eigen::Matrix3d& R);

// Rows of V divided by their length: the central projection, a valid sphere map of a mesh that is
// star-shaped from the origin.
MatX3d centralProjection(const MatX3d& V);

} // namespace spheremorph::core
