#include "ui/pairs_edit_command.h"

#include "ui/pipeline_controller.h"

namespace spheremorph::ui {

PairsEditCommand::PairsEditCommand(PipelineController* controller, core::FeaturePairs before, core::FeaturePairs after,
                                   const QString& text)
    : QUndoCommand(text), controller_(controller), before_(std::move(before)), after_(std::move(after)) {}

void PairsEditCommand::undo() { controller_->setPairs(before_); }

void PairsEditCommand::redo() { controller_->setPairs(after_); }

} // namespace spheremorph::ui
