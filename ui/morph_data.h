#pragma once
// What the GPU morph layer needs (thesis Appendix B, in GLSL 3.30 core): per merged vertex the
// positions, normals, UVs, tangents and sphere points of A and B, plus the two models' textures.
#include <QColor>
#include <QImage>
#include <QMatrix4x4>
#include <vector>

namespace spheremorph::ui {

// One static vertex buffer's worth of morph data; every array has one row per merged vertex.
struct MorphData {
  std::vector<float> positionsA, positionsB;  // #V*3
  std::vector<float> normalsA, normalsB;      // #V*3 unit normals
  std::vector<float> uvA, uvB;                // #V*2 texture coordinates (zeros without textures)
  std::vector<float> tangentsA, tangentsB;    // #V*4 tangent xyz + handedness (zeros without)
  std::vector<float> sphereA, sphereB;        // #V*3 unit sphere points (checker lon/lat)
  std::vector<quint32> indices;               // #F*3 merged triangles
  QColor colorA{219, 158, 107}, colorB{115, 163, 224};  // flat colours without textures
  QImage diffuseA, diffuseB;                  // null: use the flat colour
  QImage normalMapA, normalMapB;              // null: use the interpolated vertex normal
  QMatrix4x4 transform;                       // display placement
  // The rigid morph path as key frames at t = k/K (k = 0..K), each #V*3; empty: the linear morph.
  // Between two keys the GPU blends them linearly (core::samplePathKeyFrames bounds the error).
  std::vector<std::vector<float>> keyPositions, keyNormals;

  [[nodiscard]] int vertexCount() const { return static_cast<int>(positionsA.size() / 3); }
  // Number of key intervals K of the path (0 for the linear morph).
  [[nodiscard]] int keyIntervals() const { return keyPositions.size() > 1 ? static_cast<int>(keyPositions.size()) - 1 : 0; }

};

} // namespace spheremorph::ui
