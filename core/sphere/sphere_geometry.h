#pragma once
// Spherical-geometry helpers shared by the sphere-mapping files (plain Eigen, no CGAL).
#include "core/mesh/mesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

namespace spheremorph::core {

// Smallest triple product every feasibility test demands in double arithmetic, so that the exact
// certificate (which sees the same doubles) can only agree.
inline constexpr double kMinSafeDet = 1e-14;

// det[a b c] = a·(b×c): six times the signed volume of the tetrahedron (origin, a, b, c); positive
// when the spherical triangle abc is counter-clockwise seen from outside (thesis eq. 2.5).
inline double tripleProduct(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return a.dot(b.cross(c));
}

// Signed area of the spherical triangle of unit vectors a, b, c (Van Oosterom–Strackee).
inline double sphericalTriangleArea(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double det = tripleProduct(a, b, c);
  const double den = 1.0 + a.dot(b) + b.dot(c) + c.dot(a);
  return 2.0 * std::atan2(det, den);
}

// Row r of a #N x 3 matrix as a vector.
inline Eigen::Vector3d rowOf(const MatX3d& M, int r) { return M.row(r).transpose(); }

// An orthonormal basis (the two rows) of the tangent plane of the sphere at the unit vector x,
// for Newton steps in tangent coordinates.
inline Eigen::Matrix<double, 2, 3> tangentBasis(const Eigen::Vector3d& x) {
  Eigen::Index axis;
  x.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d e1 = x.cross(Eigen::Vector3d::Unit(axis)).normalized();
  Eigen::Matrix<double, 2, 3> T;
  T.row(0) = e1.transpose();
  T.row(1) = x.cross(e1).transpose();
  return T;
}

// For every vertex v, the faces around it written as (v, b, c) counter-clockwise, in compressed
// rows: the faces of v are k = start[v] .. start[v+1]-1 with opposite vertices b[k], c[k].
struct VertexStars {
  std::vector<int> start;  // #V+1
  std::vector<int> b, c;   // 3#F
  std::vector<int> face;   // 3#F: the face index of each entry
};

// Builds the vertex stars of faces F over nV vertices.
VertexStars buildVertexStars(const MatX3i& F, int nV);

// The objective's targets P (thesis eq. 2.6): positions minus the centre of mass of the solid
// (falling back to the surface centroid when the volume is not positive), divided by the largest
// distance to it, so |P| <= 1 and the farthest vertices weigh most.
MatX3d normalisedTargets(const MatX3d& V, const MatX3i& F, Eigen::Vector3d* centre = nullptr);

// Σ P·map(P) (thesis eq. 2.6).
double sphereObjective(const MatX3d& sphere, const MatX3d& P);

// The automatic orientation margin ε (thesis eq. 2.5 with margin, there to keep triangles from
// getting thin): 12.5 % of the mean triple product of a uniform map, i.e. 0.25·4π/#F (with area
// margins: area ratio >= 0.125 where margins hold). Measured with uncapped area margins: 0.2
// left bull's area ratio p99/p1 at 105, 0.25 gives 80 (objective 0.1 % lower).
inline double automaticEpsilon(int faceCount) { return 0.25 * 4.0 * M_PI / std::max(1, faceCount); }

// Greedy colouring of the vertex adjacency graph (vertices of one colour share no edge), for
// parallel Gauss–Seidel sweeps. Returns the vertices grouped by colour.
std::vector<std::vector<int>> colourVertices(const VertexStars& stars, int nV);

// Percentiles (0..1) of per-face area ratios: a face's share of the sphere divided by its share of
// the model's surface. Writes p01 and p99.
void areaRatioPercentiles(const MatX3d& sphere, const MatX3d& V, const MatX3i& F, double& p01, double& p99);

// Rotates X (det +1, so orientations and the certificate are unchanged) to maximise Σ P·X: the
// best rigid alignment of an initial map with the objective's targets (Kabsch).
void alignToTargets(MatX3d& X, const MatX3d& P);

// Normalises every row of X to unit length.
void normaliseRows(MatX3d& X);

} // namespace spheremorph::core
