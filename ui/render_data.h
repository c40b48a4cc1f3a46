#pragma once
// Plain CPU-side data the viewer copies into its own GPU buffers (Polyscope-style named layers),
// and converters from core types. The viewer never computes geometry; these converters only
// repackage what core computed (positions, normals, per-vertex or per-face values) as floats.
#include "core/mesh/mesh.h"

#include <QColor>
#include <QImage>
#include <QMatrix4x4>
#include <QString>
#include <QVector3D>
#include <vector>

namespace spheremorph::ui {

// A triangle surface: one render vertex per row of the attribute arrays.
struct SurfaceData {
  std::vector<float> positions;  // #n*3 xyz
  std::vector<float> normals;    // #n*3 unit normals (ignored when `flat`)
  std::vector<float> colors;     // #n*3 RGB in 0..1
  std::vector<quint32> indices;  // #t*3 counter-clockwise triangles
  std::vector<float> uvs;        // #n*2 texture coordinates, or empty
  QImage texture;                // diffuse texture (shown where `uvs` is set), or null: the colours
  bool flat = false;             // flat shading (per-triangle normals from screen derivatives)
  QMatrix4x4 transform;          // display placement (e.g. side by side), not a geometry change
};

// Line segments drawn with a width in pixels.
struct LineData {
  std::vector<float> positions;  // #s*2*3: two endpoints per segment
  std::vector<float> colors;     // #s*2*3 RGB per endpoint
  float width = 2.0f;            // pixels
  bool onTop = false;            // drawn without depth test (over the model)
  QMatrix4x4 transform;
};

// Round points (drawn as shaded discs) with a size in pixels.
struct PointData {
  std::vector<float> positions;  // #p*3
  std::vector<float> colors;     // #p*3
  float size = 10.0f;            // diameter in pixels
  bool onTop = false;
  QMatrix4x4 transform;
};

// A colour legend drawn over the view: title, range and the colour map's stops.
struct LegendData {
  QString title;
  double minValue = 0.0;
  double maxValue = 1.0;
  std::vector<QColor> stops;  // evenly spaced colours from min to max
};

// Default colour of model A (warm clay) and model B (blue-grey).
QColor modelColor(int slot);

// A smooth-shaded surface of `mesh` in one colour (uses mesh.N when present, else area-weighted
// vertex normals from core).
SurfaceData surfaceFromMesh(const core::Mesh& mesh, const QColor& color);

// The first diffuse texture (or normal map) of `materials` that can be read, or a null image.
QImage firstTexture(const std::vector<core::Material>& materials, bool normalMap);

// `s` (made by surfaceFromMesh from `mesh`) drawn with `texture` over the mesh's UVs; unchanged when
// the mesh has no UVs or the texture is null.
void addTexture(SurfaceData& s, const core::Mesh& mesh, const QImage& texture);

// A surface of (V, F) with one colour per face (`faceColors` #F×3 RGB 0..1), drawn flat.
// V: #V x 3, F: #F x 3.
SurfaceData surfaceWithFaceColors(const core::MatX3d& V, const core::MatX3i& F,
                                  const std::vector<QColor>& faceColors);

// A smooth surface coloured per vertex by `values` through the colour map `stops` over [lo, hi].
SurfaceData surfaceWithVertexValues(const core::Mesh& mesh, const Eigen::VectorXd& values, double lo,
                                    double hi, const std::vector<QColor>& stops);

// The perceptually ordered colour map used for scalar fields (viridis-like, 9 stops).
std::vector<QColor> scalarColorMap();

// Colour of `value` in [lo, hi] through the evenly spaced `stops`.
QColor mapColor(double value, double lo, double hi, const std::vector<QColor>& stops);

// A distinct colour for category `index` (regions), by golden-ratio hue steps.
QColor categoryColor(int index);

// Every edge of the closed triangulation (X, F) once, as line segments of one colour, with the
// points scaled by `lift` (1.003 draws a sphere map's edges just above its surface).
LineData edgeLines(const core::MatX3d& X, const core::MatX3i& F, const QColor& color, float lift = 1.0f);

// Bounding-box centre and half-diagonal of V (#V x 3).
void boundingSphere(const core::MatX3d& V, QVector3D& center, float& radius);

// Display transform that scales V's bounding box to diagonal 2 (radius 1), centres it at the
// origin, then moves it by `offset`. Used to place A and B next to each other.
QMatrix4x4 normalisingTransform(const core::MatX3d& V, const QVector3D& offset);

} // namespace spheremorph::ui
