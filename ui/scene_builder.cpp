#include "ui/scene_builder.h"

#include "ui/mesh_viewer.h"
#include "ui/pipeline_controller.h"

namespace spheremorph::ui {

bool viewAvailable(View view, const SceneInputs& in) {
  switch (view) {
  case View::ModelA: return in.models[0] != nullptr;
  case View::ModelB: return in.models[1] != nullptr;
  case View::SideBySide: return in.models[0] || in.models[1];
  default: return false;
  }
}

namespace {

void addModel(MeshViewer& viewer, const ModelState& model, int slot, const QMatrix4x4& transform) {
  SurfaceData s = surfaceFromMesh(model.mesh, modelColor(slot));
  s.transform = transform;
  viewer.setSurface(slot == 0 ? QStringLiteral("model A") : QStringLiteral("model B"), std::move(s));
}

} // namespace

bool buildScene(MeshViewer& viewer, View view, const SceneInputs& in) {
  viewer.clearLayers();
  if (!viewAvailable(view, in)) return false;
  switch (view) {
  case View::ModelA: addModel(viewer, *in.models[0], 0, QMatrix4x4()); break;
  case View::ModelB: addModel(viewer, *in.models[1], 1, QMatrix4x4()); break;
  case View::SideBySide:
    // Each model scaled to radius 1 and placed left (A) and right (B) of the origin.
    for (int slot = 0; slot < 2; ++slot)
      if (in.models[slot])
        addModel(viewer, *in.models[slot], slot,
                 normalisingTransform(in.models[slot]->mesh.V, QVector3D(slot == 0 ? -1.1f : 1.1f, 0.0f, 0.0f)));
    break;
  default: return false;
  }
  return true;
}

} // namespace spheremorph::ui
