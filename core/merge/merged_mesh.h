#pragma once
// The merged topology of thesis §2.3: one closed triangle mesh that is both model A and model B.
#include "core/mesh/mesh.h"

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace spheremorph::core {

// Where a merged vertex lies on one original model: at a vertex, on an edge, or inside a face,
// with weights such that its position is Σ w_k · V[corner_k] (and likewise for every attribute).
struct SurfacePoint {
  enum Kind : std::uint8_t { Vertex, Edge, Face };
  Kind kind = Vertex;
  int index = -1;                       // Vertex: vertex; Edge: half-edge 3f+k (from -> to); Face: face
  Eigen::Vector3d w{1.0, 0.0, 0.0};     // Vertex: (1,0,0); Edge: (1-u, u, 0); Face: barycentric
};

// How a merged vertex came about.
enum class MergedVertexOrigin : std::uint8_t {
  AVertex,        // a vertex of A (inside a face of B, or on an edge of B)
  BVertex,        // a vertex of B (inside a face of A, or on an edge of A)
  SharedVertex,   // a vertex of A at exactly the same place as a vertex of B
  Intersection,   // an edge of A crossing an edge of B
};

// One closed manifold triangle mesh that is both A and B (thesis Figure 2.8, 2.10).
struct MergedMesh {
  MatX3i F;                     // #M x 3 faces, counter-clockwise seen from outside
  MatX3d VA, VB;                // #Mv x 3: each merged vertex on A's and on B's original surface
  MatX3d NA, NB;                // #Mv x 3 unit normals on A / B (interpolated vertex normals)
  MatX2d UVA, UVB;              // #Mv x 2 texture coordinates, or empty when the model has none
  MatX4d TA, TB;                // #Mv x 4 tangents (xyz, handedness), or empty
  Eigen::VectorXi materialA, materialB;  // #M: material index on A / on B, or -1
  std::vector<Material> materialsA, materialsB;  // the models' material tables
  Eigen::VectorXi faceA, faceB;  // #M: the face of A / of B each merged face lies in
  MatX3d sphere;                // #Mv x 3 positions on the common sphere
  std::vector<int> aVertexToMerged, bVertexToMerged;  // #V_A / #V_B: the merged vertex of each
  std::vector<SurfacePoint> onA, onB;                 // #Mv: provenance on each model
  std::vector<MergedVertexOrigin> origin;             // #Mv
  int intersections = 0;        // edge–edge crossings (merged vertices of origin Intersection)

  [[nodiscard]] int vertexCount() const { return static_cast<int>(VA.rows()); }
  [[nodiscard]] int faceCount() const { return static_cast<int>(F.rows()); }
};

// Evaluates a per-vertex attribute matrix X (one row per vertex of the model) at a surface point
// of that model, whose faces are F.
template <typename Matrix>
Eigen::Matrix<double, 1, Matrix::ColsAtCompileTime> evaluateAt(const SurfacePoint& p, const Matrix& X,
                                                               const MatX3i& F) {
  switch (p.kind) {
    case SurfacePoint::Vertex: return X.row(p.index);
    case SurfacePoint::Edge: {
      const int f = p.index / 3, k = p.index % 3;
      return p.w(0) * X.row(F(f, k)) + p.w(1) * X.row(F(f, (k + 1) % 3));
    }
    case SurfacePoint::Face:
    default:
      return p.w(0) * X.row(F(p.index, 0)) + p.w(1) * X.row(F(p.index, 1)) + p.w(2) * X.row(F(p.index, 2));
  }
}

} // namespace spheremorph::core
