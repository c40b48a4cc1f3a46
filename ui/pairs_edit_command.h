#pragma once
// One undoable edit of the feature pairs: redo gives the controller the new pairs, undo the old.
#include "core/features/feature_pairs.h"

#include <QUndoCommand>

namespace spheremorph::ui {

class PipelineController;

// Replaces the controller's pairs (which reruns the feature map, the merge and the morph).
class PairsEditCommand : public QUndoCommand {
public:
  PairsEditCommand(PipelineController* controller, core::FeaturePairs before, core::FeaturePairs after, const QString& text);
  void undo() override;
  void redo() override;

private:
  PipelineController* controller_;
  core::FeaturePairs before_, after_;
};

} // namespace spheremorph::ui
