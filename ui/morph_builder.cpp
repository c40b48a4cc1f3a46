#include "ui/morph_builder.h"

#include "ui/render_data.h"

namespace spheremorph::ui {

namespace {

template <typename M>
std::vector<float> toFloats(const M& X, int rows, int cols) {
  std::vector<float> out(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols), 0.0f);
  if (X.rows() != rows || X.cols() < cols) return out;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) out[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c)] = static_cast<float>(X(r, c));
  return out;
}

} // namespace

MorphData morphDataFromMerged(const core::MergedMesh& m) {
  MorphData d;
  const int n = m.vertexCount();
  d.positionsA = toFloats(m.VA, n, 3);
  d.positionsB = toFloats(m.VB, n, 3);
  d.normalsA = toFloats(m.NA, n, 3);
  d.normalsB = toFloats(m.NB, n, 3);
  d.uvA = toFloats(m.UVA, n, 2);
  d.uvB = toFloats(m.UVB, n, 2);
  d.tangentsA = toFloats(m.TA, n, 4);
  d.tangentsB = toFloats(m.TB, n, 4);
  d.sphereA = toFloats(m.sphere, n, 3);
  d.sphereB = d.sphereA;
  d.indices.reserve(static_cast<std::size_t>(m.faceCount()) * 3);
  for (int f = 0; f < m.faceCount(); ++f)
    for (int k = 0; k < 3; ++k) d.indices.push_back(static_cast<quint32>(m.F(f, k)));
  // A model without UVs cannot show its texture: keep its flat colour.
  if (m.UVA.rows() == n) d.diffuseA = firstTexture(m.materialsA, false), d.normalMapA = firstTexture(m.materialsA, true);
  if (m.UVB.rows() == n) d.diffuseB = firstTexture(m.materialsB, false), d.normalMapB = firstTexture(m.materialsB, true);
  // Without a texture each model keeps the viewer's colour for it, so the blend shows.
  d.colorA = modelColor(0);
  d.colorB = modelColor(1);
  return d;
}

MorphData morphDataFromMerged(const core::MergedMesh& merged, const core::PathKeyFrames& keys) {
  MorphData d = morphDataFromMerged(merged);
  const int n = merged.vertexCount();
  for (std::size_t k = 0; k < keys.positions.size(); ++k) {
    d.keyPositions.push_back(toFloats(keys.positions[k], n, 3));
    d.keyNormals.push_back(toFloats(keys.normals[k], n, 3));
  }
  return d;
}

} // namespace spheremorph::ui
