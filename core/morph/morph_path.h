#pragma once
// The morph path: how a merged vertex travels from its place on A to its place on B. Linear is the
// thesis's path (§2.3, eq. 6.6); rigid is an as-rigid-as-possible path after Alexa, Cohen-Or and
// Levin 2000 and Xu, Zhang, Wang and Bao 2005 (Poisson shape interpolation), built once per merged
// mesh and evaluated per t.
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/merge/merged_mesh.h"
#include "core/morph/turned_patches.h"

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace spheremorph::core {

// Settings of the rigid path.
struct MorphPathOptions {
  // A face turns and stretches by its own polar decomposition only when its shape quality
  // 4√3·area/Σ|e|² (1 equilateral, 0 degenerate) is at least this at both ends, and its area at
  // least 1e-4 of the mean face's at both; a flatter or tinier one takes the rotation of the face
  // the lift reaches it from and blends its edges linearly in that frame. Below 1e-6 the rotation is rounding noise (a model morphed into itself folded half its
  // faces with 1e-9); 0.02 made 9–15 % of the benchmark's faces blend and swelled its in-betweens.
  double minShapeQuality = 1e-6;
  // Each half-edge weighs 1/ℓ² in the least-squares solve (ℓ: its mean length at the two ends), so
  // that the overlay's small faces keep their shape as well as the large ones; ℓ is taken as at
  // least this fraction of the median, which bounds the system's condition.
  double edgeWeightFloor = 0.01;
  // Each frame is scaled about its centroid so that it encloses (1 − t)·V(A) + t·V(B): the
  // solve alone swells the in-betweens of real pairs by 2–7 % where the map twists thin parts
  // (their per-face rotations disagree and the least squares rounds them off). A uniform scale
  // changes no face's orientation and no shape, only the size.
  bool holdVolume = true;
  int threads = 0;  // threads for the factorisation and the per-frame work; 0: all cores
};

// What building the path found, for reports and benchmarks.
struct MorphPathStats {
  int rigidFaces = 0;              // faces that turn and stretch by their own polar decomposition
  int followingFaces = 0;          // faces flat or tiny at an end: a neighbour's rotation, linear stretch
  double maxTurnDeg = 0;           // the largest rotation angle of a face, as lifted (up to 360°)
  // Share of A's area whose faces turn by more than 180° as lifted: a part turned that far (on
  // cow -> bull the tail, which the bull holds raised and curled, and a hind leg)
  // turns over on the way, and the faces whose normals then point against both ends are counted
  // as flipped although the path follows the map.
  double overHalfTurnArea = 0;
  std::vector<TurnedPatch> turnedPatches;  // those parts, each at least 0.1 % of A's area, largest first
  double conditionEstimate = 0;    // λ_max/λ_min estimate of the pinned Laplacian (power iterations)
  double endResidual = 0;          // max |solve(t) − end| / diagonal at t = 0 and 1, before the end correction
  double rotationSeconds = 0;      // polar decompositions, the lift and the turned parts
  double factorSeconds = 0;        // the Laplacian's analysis and factorisation
  double checkSeconds = 0;         // the condition estimate and the end residuals
};

class MorphPath;

// Result of buildMorphPath().
struct MorphPathResult {
  Status status = Status::Ok;
  std::string message;
  std::shared_ptr<const MorphPath> path;  // set when status is Ok
  MorphPathStats stats;
};

// The as-rigid-as-possible path of one merged mesh. Each face's affine map A → B is split by polar
// decomposition into a rotation R and a symmetric stretch P = V·diag(s)·Vᵀ. The rotations are lifted
// to unit quaternions with signs that agree between neighbours (grown from the face nearest the
// global best-fit rotation along the smallest rotation differences, as in Prim's algorithm), so a
// part that turns 200° takes the long way round together with its neighbours. At t every edge of a
// face aims at R(t)·V·diag(s^t)·Vᵀ·e_A: the rotation along its geodesic, the stretch geometrically
// (its determinant never passes through zero, and an area-preserving stretch keeps the area on the
// way). A face flat or tiny at an end takes a neighbour's rotation and aims at
// R(t)·((1−t)·e_A + t·Rᵀ·e_B). One sparse least-squares solve, with a factorisation made once,
// recovers the positions; the centroid moves on a straight line. Edge weights 1/ℓ² keep small
// faces of the overlay from being folded by the errors of large ones. The solve reproduces the
// ends to its rounding (reported as endResidual); that residual is then blended out linearly in t,
// so frame 0 is A and the last frame B exactly. With holdVolume each frame is then scaled about
// its centroid to the blended volume of the ends.
class MorphPath {
public:
  // Positions at t (#Mv x 3). Throws Error(BadInput) when t is outside [0, 1].
  [[nodiscard]] MatX3d positions(double t) const;
  // Positions at t as the solve gives them, before the volume is held (the same as positions()
  // when the path was built without holdVolume).
  [[nodiscard]] MatX3d solvedPositions(double t) const;
  // Unit vertex normals at t: A's and B's normals carried by each vertex's rotation (#Mv x 3).
  [[nodiscard]] MatX3d normals(double t) const;
  // Number of merged vertices.
  [[nodiscard]] int vertexCount() const { return n_; }
  // The angle each face turns on the way (#M, radians, up to 2π): its rotation as lifted. Faces
  // beyond π turn over on the way (the map turns them round), wherever the solve puts them.
  [[nodiscard]] Eigen::VectorXd turnAngles() const { return rotationLog_.rowwise().norm(); }

private:
  friend MorphPathResult buildMorphPath(const MergedMesh&, const MorphPathOptions&, Progress&);
  struct Solver;
  // The least-squares solve at t, before the end correction.
  [[nodiscard]] MatX3d solve(double t) const;
  // Face f's three target edges at t (3 x 3, one per row).
  void faceTargets(Eigen::Index f, double t, Eigen::Ref<MatX3d> out) const;
  std::shared_ptr<const Solver> solver_;
  MatX3i F_;
  MatX3d VA_;                      // #Mv x 3: the positions on A (the faces' edges on A, taken per frame)
  MatX3d rotationLog_;             // #M x 3: lifted rotation vectors (angle · axis, angle in [0, 2π])
  std::vector<Eigen::Quaterniond> stretchFrame_;  // #M: V of the face's stretch, as a rotation
  MatX3d stretchScale_;            // #M x 3: s of the face's stretch
  std::vector<int> degenerateSlot_;  // #M: for a face flat or tiny at an end, its row block in ...
  MatX3d degenerateEdgeB_;           // ... these B edges rotated back by its R (3 rows each); else -1
  Eigen::VectorXd weight_;         // 3#M: half-edge weights of the solve
  MatX3d endCorrection_[2];        // #Mv x 3: A − solve(0), B − solve(1)
  MatX3d vertexLog_;               // #Mv x 3: mean rotation vector of each vertex's faces
  MatX3d NA_, NB_;                 // #Mv x 3: normals at the ends
  Eigen::RowVector3d centroidA_, centroidB_;
  double volumeA_ = 0, volumeB_ = 0;  // signed volumes of the ends
  bool holdVolume_ = false;
  int n_ = 0;
  int threads_ = 1;
};

// Builds the rigid path of a merged mesh (a few linear-time passes and one sparse factorisation).
// Polls `progress` between its phases; Cancelled then, with no path.
MorphPathResult buildMorphPath(const MergedMesh& merged, const MorphPathOptions& options = {},
                               Progress& progress = nullProgress());

} // namespace spheremorph::core
