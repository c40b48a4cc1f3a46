#pragma once
// Decides which layers the viewer shows for a view, from the controller's results.
#include "ui/views.h"

#include <QColor>
#include <memory>

namespace spheremorph::core {
struct FeatureCorrespondenceResult;
struct FeaturePairs;
struct InterSurfaceMapResult;
}

namespace spheremorph::ui {

class MeshViewer;
struct ModelState;
struct SphereState;
struct MorphState;

// The results a view may draw (null where a stage has not run).
struct SceneInputs {
  std::shared_ptr<const ModelState> models[2];
  std::shared_ptr<const SphereState> spheres[2];
  std::shared_ptr<const core::FeatureCorrespondenceResult> correspondence;
  std::shared_ptr<const core::FeaturePairs> pairs;
  std::shared_ptr<const core::InterSurfaceMapResult> featureMap;  // both maps as the merge uses them
  std::shared_ptr<const MorphState> morph;
  int selectedPair = -1;  // highlighted in the feature view
};

// True when `inputs` hold what `view` needs.
bool viewAvailable(View view, const SceneInputs& inputs);

// Replaces the viewer's layers with those of `view`. Returns false (and clears the viewer)
// when the view's inputs are missing.
bool buildScene(MeshViewer& viewer, View view, const SceneInputs& inputs);

// Redraws only the feature view's pair lines and ends (cheap: used while a pair is dragged).
void updatePairLayers(MeshViewer& viewer, const SceneInputs& inputs);

// Name of the surface layer of model `slot` (0 = A, 1 = B) in the views that show the models.
QString modelLayerName(int slot);

// Colour of the feature-pair lines and ends: automatic, manual, disabled, selected.
QColor pairColor(bool manual, bool enabled, bool selected);

} // namespace spheremorph::ui
