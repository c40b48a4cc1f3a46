#pragma once
// What the cursor's ray hits on a surface layer: through the layer's AABB tree once it is built
// (core::RayPicker, built off the GUI thread), by testing every triangle until then.
#include "core/mesh/ray_picker.h"
#include "ui/render_data.h"

#include <QVector3D>
#include <optional>

namespace spheremorph::ui {

// A hit on a surface layer.
struct SurfaceHit {
  int triangle = -1;  // index into the layer's triangles
  int vertex = -1;    // the hit triangle's render vertex nearest to the hit point
  QVector3D world;    // hit point after the layer's display transform
};

// The first triangle of `s` placed by `transform` that the world-space ray from `from` along `dir`
// meets; `picker` (built from s's positions and indices, without the transform) or null.
std::optional<SurfaceHit> pickSurfaceData(const SurfaceData& s, const QMatrix4x4& transform, const core::RayPicker* picker,
                                          QVector3D from, QVector3D dir);

} // namespace spheremorph::ui
