#pragma once
// The plain triangle-mesh value type every stage consumes (libigl style: Eigen matrices).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace spheremorph::core {

using MatX3d = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using MatX2d = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
using MatX4d = Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor>;
using MatX3i = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

// A surface material: a diffuse colour and optional texture files (absolute paths or empty).
struct Material {
  std::string name;
  Eigen::Vector3d diffuse{0.8, 0.8, 0.8};
  std::string diffuseTexture;  // diffuse (albedo) texture file
  std::string normalMap;       // tangent-space normal map file
};

// A triangle mesh with optional per-vertex attributes. Faces are counter-clockwise seen from
// outside. Optional matrices are either empty or have one row per vertex (or face).
struct Mesh {
  MatX3d V;                  // V:  #V x 3 positions
  MatX3i F;                  // F:  #F x 3 vertex indices
  MatX3d N;                  // N:  #V x 3 unit normals, or empty
  MatX2d UV;                 // UV: #V x 2 texture coordinates, or empty
  MatX4d T;                  // T:  #V x 4 tangents (xyz, handedness w), or empty
  Eigen::VectorXi faceMaterial;   // #F material indices into `materials`, or empty
  std::vector<Material> materials;
  std::string name;          // file name it came from (for messages), may be empty

  [[nodiscard]] int vertexCount() const { return static_cast<int>(V.rows()); }
  [[nodiscard]] int faceCount() const { return static_cast<int>(F.rows()); }
  [[nodiscard]] bool hasNormals() const { return N.rows() == V.rows() && V.rows() > 0; }
  [[nodiscard]] bool hasUV() const { return UV.rows() == V.rows() && V.rows() > 0; }
  [[nodiscard]] bool hasTangents() const { return T.rows() == V.rows() && V.rows() > 0; }
};

// Area-weighted per-vertex unit normals of a mesh (zero rows for isolated vertices).
MatX3d vertexNormals(const MatX3d& V, const MatX3i& F);

// Per-face areas (#F).
Eigen::VectorXd faceAreas(const MatX3d& V, const MatX3i& F);

// Length of the bounding-box diagonal (0 for an empty mesh).
double boundingBoxDiagonal(const MatX3d& V);

// The mesh moved by a similarity transform T (4x4, maps a point p to T·[p;1]); normals and
// tangents are rotated (and renormalised), faces keep their order.
Mesh transformedMesh(const Mesh& mesh, const Eigen::Matrix4d& T);

// Signed volume enclosed by a closed mesh (positive when faces point outward).
double signedVolume(const MatX3d& V, const MatX3i& F);

} // namespace spheremorph::core
