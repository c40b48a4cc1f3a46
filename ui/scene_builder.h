#pragma once
// Decides which layers the viewer shows for a view, from the controller's results.
#include "ui/views.h"

#include <memory>

namespace spheremorph::ui {

class MeshViewer;
struct ModelState;

// The results a view may draw (null where a stage has not run).
struct SceneInputs {
  std::shared_ptr<const ModelState> models[2];
};

// True when `inputs` hold what `view` needs.
bool viewAvailable(View view, const SceneInputs& inputs);

// Replaces the viewer's layers with those of `view`. Returns false (and clears the viewer)
// when the view's inputs are missing.
bool buildScene(MeshViewer& viewer, View view, const SceneInputs& inputs);

} // namespace spheremorph::ui
