#include "ui/render_data.h"

#include <QImageReader>

#include <algorithm>
#include <cmath>

namespace spheremorph::ui {

QColor modelColor(int slot) { return slot == 0 ? QColor::fromRgbF(0.86f, 0.62f, 0.42f) : QColor::fromRgbF(0.45f, 0.64f, 0.88f); }

namespace {

void pushColor(std::vector<float>& out, const QColor& c) {
  out.push_back(static_cast<float>(c.redF()));
  out.push_back(static_cast<float>(c.greenF()));
  out.push_back(static_cast<float>(c.blueF()));
}

void pushRow(std::vector<float>& out, const core::MatX3d& M, int row) {
  out.push_back(static_cast<float>(M(row, 0)));
  out.push_back(static_cast<float>(M(row, 1)));
  out.push_back(static_cast<float>(M(row, 2)));
}

} // namespace

SurfaceData surfaceFromMesh(const core::Mesh& mesh, const QColor& color) {
  SurfaceData s;
  const core::MatX3d N = mesh.hasNormals() ? mesh.N : core::vertexNormals(mesh.V, mesh.F);
  const int n = mesh.vertexCount();
  s.positions.reserve(3 * static_cast<std::size_t>(n));
  s.normals.reserve(3 * static_cast<std::size_t>(n));
  s.colors.reserve(3 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    pushRow(s.positions, mesh.V, i);
    pushRow(s.normals, N, i);
    pushColor(s.colors, color);
  }
  s.indices.reserve(3 * static_cast<std::size_t>(mesh.faceCount()));
  for (int f = 0; f < mesh.faceCount(); ++f)
    for (int k = 0; k < 3; ++k) s.indices.push_back(static_cast<quint32>(mesh.F(f, k)));
  return s;
}

QImage firstTexture(const std::vector<core::Material>& materials, bool normalMap) {
  for (const auto& m : materials) {
    const std::string& path = normalMap ? m.normalMap : m.diffuseTexture;
    if (path.empty()) continue;
    QImageReader reader(QString::fromStdString(path));
    QImage image = reader.read();
    if (!image.isNull()) return image;
  }
  return {};
}

void addTexture(SurfaceData& s, const core::Mesh& mesh, const QImage& texture) {
  if (!mesh.hasUV() || texture.isNull()) return;
  s.uvs.clear();
  s.uvs.reserve(2 * static_cast<std::size_t>(mesh.vertexCount()));
  for (int i = 0; i < mesh.vertexCount(); ++i) {
    s.uvs.push_back(static_cast<float>(mesh.UV(i, 0)));
    s.uvs.push_back(static_cast<float>(mesh.UV(i, 1)));
  }
  s.texture = texture;
}

SurfaceData surfaceWithFaceColors(const core::MatX3d& V, const core::MatX3i& F,
                                  const std::vector<QColor>& faceColors) {
  SurfaceData s;
  s.flat = true;
  const auto nf = static_cast<std::size_t>(F.rows());
  s.positions.reserve(9 * nf);
  s.normals.assign(9 * nf, 0.0f);
  s.colors.reserve(9 * nf);
  s.indices.reserve(3 * nf);
  for (int f = 0; f < F.rows(); ++f) {
    const QColor c = static_cast<std::size_t>(f) < faceColors.size() ? faceColors[static_cast<std::size_t>(f)] : QColor(200, 200, 200);
    for (int k = 0; k < 3; ++k) {
      pushRow(s.positions, V, F(f, k));
      pushColor(s.colors, c);
      s.indices.push_back(static_cast<quint32>(3 * f + k));
    }
  }
  return s;
}

std::vector<QColor> scalarColorMap() {
  // Viridis sampled at 9 evenly spaced points.
  return {QColor(68, 1, 84),    QColor(71, 44, 122),  QColor(59, 81, 139),  QColor(44, 113, 142), QColor(33, 144, 141),
          QColor(39, 173, 129), QColor(92, 200, 99),  QColor(170, 220, 50), QColor(253, 231, 37)};
}

QColor mapColor(double value, double lo, double hi, const std::vector<QColor>& stops) {
  if (stops.empty()) return QColor(200, 200, 200);
  if (stops.size() == 1 || !(hi > lo)) return stops.front();
  double u = std::clamp((value - lo) / (hi - lo), 0.0, 1.0) * static_cast<double>(stops.size() - 1);
  if (!std::isfinite(u)) u = 0.0;
  const auto i = std::min(static_cast<std::size_t>(u), stops.size() - 2);
  const double w = u - static_cast<double>(i);
  const QColor& a = stops[i];
  const QColor& b = stops[i + 1];
  return QColor::fromRgbF(static_cast<float>(a.redF() + w * (b.redF() - a.redF())),
                          static_cast<float>(a.greenF() + w * (b.greenF() - a.greenF())),
                          static_cast<float>(a.blueF() + w * (b.blueF() - a.blueF())));
}

SurfaceData surfaceWithVertexValues(const core::Mesh& mesh, const Eigen::VectorXd& values, double lo,
                                    double hi, const std::vector<QColor>& stops) {
  SurfaceData s = surfaceFromMesh(mesh, QColor(200, 200, 200));
  for (int i = 0; i < mesh.vertexCount() && i < values.size(); ++i) {
    const QColor c = mapColor(values[i], lo, hi, stops);
    s.colors[3 * static_cast<std::size_t>(i) + 0] = static_cast<float>(c.redF());
    s.colors[3 * static_cast<std::size_t>(i) + 1] = static_cast<float>(c.greenF());
    s.colors[3 * static_cast<std::size_t>(i) + 2] = static_cast<float>(c.blueF());
  }
  return s;
}

QColor categoryColor(int index) {
  const double golden = 0.618033988749895;
  const double h = std::fmod(0.11 + golden * index, 1.0);
  const double sat = (index % 3 == 1) ? 0.55 : 0.7;
  const double val = (index % 2 == 1) ? 0.8 : 0.95;
  return QColor::fromHsvF(static_cast<float>(h), static_cast<float>(sat), static_cast<float>(val));
}

LineData edgeLines(const core::MatX3d& X, const core::MatX3i& F, const QColor& color, float lift) {
  LineData l;
  l.width = 1.0f;
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = F(f, k), j = F(f, (k + 1) % 3);
      if (i > j) continue;  // a closed surface has each edge once in each direction
      for (int v : {i, j}) {
        for (int d = 0; d < 3; ++d) l.positions.push_back(lift * static_cast<float>(X(v, d)));
        pushColor(l.colors, color);
      }
    }
  return l;
}

void boundingSphere(const core::MatX3d& V, QVector3D& center, float& radius) {
  if (V.rows() == 0) {
    center = QVector3D();
    radius = 1.0f;
    return;
  }
  const Eigen::RowVector3d lo = V.colwise().minCoeff();
  const Eigen::RowVector3d hi = V.colwise().maxCoeff();
  const Eigen::RowVector3d c = 0.5 * (lo + hi);
  center = QVector3D(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()));
  radius = static_cast<float>(0.5 * (hi - lo).norm());
  if (!(radius > 0.0f)) radius = 1.0f;
}

QMatrix4x4 normalisingTransform(const core::MatX3d& V, const QVector3D& offset) {
  QVector3D c;
  float r = 1.0f;
  boundingSphere(V, c, r);
  QMatrix4x4 m;
  m.translate(offset);
  m.scale(1.0f / r);
  m.translate(-c);
  return m;
}

} // namespace spheremorph::ui
