#pragma once
// The morph path: how a merged vertex travels from its place on A to its place on B. Linear is the
// thesis's path (§2.3, eq. 6.6); rigid is an as-rigid-as-possible path after Alexa, Cohen-Or and
// Levin 2000 and Xu, Zhang, Wang and Bao 2005 (Poisson shape interpolation), built once per merged
// mesh and evaluated per t.
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/merge/merged_mesh.h"

#include <memory>
#include <string>

namespace spheremorph::core {

// How the in-betweens are made.
enum class PathMethod {
  Rigid,   // every face turns along its rotation's geodesic and stretches linearly (default)
  Linear,  // every vertex moves on the straight line from A to B (the thesis)
};

// "rigid" / "linear".
const char* pathMethodName(PathMethod method);
// Parses "rigid" or "linear"; false for anything else (method unchanged).
bool parsePathMethod(const std::string& text, PathMethod& method);

// Settings of the rigid path.
struct MorphPathOptions {
  // A face's own rotation is reliable only when its shape quality 4√3·area/Σ|e|² (1 for an
  // equilateral triangle, 0 for a degenerate one) is at least this at both ends (the overlay's
  // slivers are not), ...
  double minShapeQuality = 0.02;
  // ... its map stretches by at most this ratio between its largest and smallest singular value,
  // and its normal does not turn over (n_A·n_B > 0).
  double maxStretchRatio = 10.0;
  // Two neighbours' rotations are unwrapped together (the second takes the branch nearest the
  // first) only when they differ by at most this angle; farther, the branch nearest the global
  // rotation is taken, so noise cannot wind the field up. A reliable face keeps its own rotation
  // when it is within this angle of its neighbourhood's mean (coherencePasses rounds of
  // averaging); every other face follows the best-fit rotation of the whole model.
  double coherenceDeg = 15.0;
  int coherencePasses = 10;
  int threads = 0;  // threads for the factorisation and the per-frame work; 0: all cores
};

// What building the path found, for reports and benchmarks.
struct MorphPathStats {
  int rigidFaces = 0;              // faces that turn with their own (coherent) rotation
  int followingFaces = 0;          // faces that follow the whole model's rotation
  double maxTurnDeg = 0;           // the largest rotation angle of a face, after unwrapping
  double conditionEstimate = 0;    // λ_max/λ_min estimate of the pinned Laplacian (power iterations)
  double endResidual = 0;          // max |frame(t) − end| / bounding-box diagonal at t = 0 and 1, measured
  double rotationSeconds = 0;      // polar decompositions and unwrapping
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
// decomposition into a rotation R and a stretch; the rotation logarithms are unwrapped across
// neighbouring faces (grown from the face nearest the global best-fit rotation along the smallest
// rotation differences, as in Prim's algorithm), so a part that turns 200° takes the long way round
// together with its neighbours, while incoherent faces fall back to the branch nearest the global
// rotation. At t every edge of
// a face aims at R(t)·((1−t)·e_A + t·Rᵀ·e_B), and one sparse least-squares solve, with a
// factorisation made once, recovers the positions; the centroid moves on a straight line. The
// normal equations are a combinatorial (uniform-weight) edge Laplacian, so slivers of the overlay
// do not enter its conditioning. At t = 0 and t = 1 the targets are exactly A's and B's edges, so
// the solve reproduces the ends (to rounding).
class MorphPath {
public:
  // Positions at t (#Mv x 3). Throws Error(BadInput) when t is outside [0, 1].
  [[nodiscard]] MatX3d positions(double t) const;
  // Unit vertex normals at t: A's and B's normals carried by each vertex's rotation (#Mv x 3).
  [[nodiscard]] MatX3d normals(double t) const;
  // Number of merged vertices.
  [[nodiscard]] int vertexCount() const { return n_; }

private:
  friend MorphPathResult buildMorphPath(const MergedMesh&, const MorphPathOptions&, Progress&);
  struct Solver;
  std::shared_ptr<const Solver> solver_;
  MatX3i F_;
  MatX3d halfEdgeA_, halfEdgeB_;   // 3#M x 3: edge vectors on A, and B's rotated back by the face's R
  MatX3d rotationLog_;             // #M x 3: unwrapped rotation vectors (angle · axis)
  MatX3d vertexLog_;               // #Mv x 3: mean rotation vector of each vertex's faces
  MatX3d NA_, NB_;                 // #Mv x 3: normals at the ends
  Eigen::RowVector3d centroidA_, centroidB_;
  int n_ = 0;
  int threads_ = 1;
};

// Builds the rigid path of a merged mesh (a few linear-time passes and one sparse factorisation).
// Polls `progress` between its phases; Cancelled then, with no path.
MorphPathResult buildMorphPath(const MergedMesh& merged, const MorphPathOptions& options = {},
                               Progress& progress = nullProgress());

} // namespace spheremorph::core
