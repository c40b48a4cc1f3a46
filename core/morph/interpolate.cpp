#include "core/morph/interpolate.h"

namespace spheremorph::core {

namespace {
// (1-t)·X + t·Y when both exist, else whichever exists (empty when neither does).
template <typename Matrix>
Matrix blend(const Matrix& X, const Matrix& Y, double t, Eigen::Index rows) {
  const bool hx = X.rows() == rows && rows > 0, hy = Y.rows() == rows && rows > 0;
  if (hx && hy) return (1.0 - t) * X + t * Y;
  if (hx) return X;
  if (hy) return Y;
  return Matrix();
}
} // namespace

Mesh interpolateMorph(const MergedMesh& merged, double t) {
  Mesh m;
  const Eigen::Index n = merged.VA.rows();
  m.F = merged.F;
  m.V = (1.0 - t) * merged.VA + t * merged.VB;
  m.N = blend(merged.NA, merged.NB, t, n);
  for (Eigen::Index i = 0; i < m.N.rows(); ++i) {
    const double len = m.N.row(i).norm();
    if (len > 0) m.N.row(i) /= len;
  }
  m.UV = blend(merged.UVA, merged.UVB, t, n);
  m.T = blend(merged.TA, merged.TB, t, n);
  const bool fromA = t < 0.5;
  for (Eigen::Index i = 0; i < m.T.rows(); ++i) {
    const double len = m.T.row(i).head<3>().norm();
    if (len > 0) m.T.row(i).head<3>() /= len;
    const MatX4d& side = (fromA && merged.TA.rows() == n) || merged.TB.rows() != n ? merged.TA : merged.TB;
    m.T(i, 3) = side(i, 3) < 0 ? -1.0 : 1.0;
  }
  const Eigen::VectorXi& material = fromA ? merged.materialA : merged.materialB;
  const std::vector<Material>& materials = fromA ? merged.materialsA : merged.materialsB;
  if (!materials.empty() && material.size() == m.F.rows() && (material.array() >= 0).all()) {
    m.faceMaterial = material;
    m.materials = materials;
  }
  m.name = "morph";
  return m;
}

Mesh morphFrame(const MergedMesh& merged, const MorphPath* path, double t) {
  if (!(t >= 0.0 && t <= 1.0)) throw Error(Status::BadInput, "the morph parameter t must lie in [0, 1], got " + std::to_string(t));
  Mesh m = interpolateMorph(merged, t);
  if (path) {
    m.V = path->positions(t);
    m.N = path->normals(t);
  }
  return m;
}

} // namespace spheremorph::core
