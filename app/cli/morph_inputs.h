#pragma once
// What `spheremorph-cli morph` reads before the pipeline runs and tells the user around it.
#include "app/cli/morph_args.h"

#include "core/common/json.h"
#include "core/pipeline/pipeline.h"

#include <string>

namespace spheremorph::cli {

// The pipeline's inputs: both models (repaired with --repair, the changes printed and listed in
// report["repairs"]["a" / "b"]) and the pairs given by file. Throws core::Error (I/O).
core::PipelineInputs readInputs(const MorphRequest& request, core::Json& report);

// Tells the user (stderr) which given pairs the inter-surface map could not make meet.
void warnUnreachable(core::Pipeline& pipeline);

// Tells on stderr when the automatic alignment had a turned-round rival almost as good, or when
// the pairs chose the pose over the closest fit of the surfaces.
void warnUncertainAlignment(core::Pipeline& pipeline);

// Why the models cannot be morphed: one line per model that failed validation, each with what to
// try for that model (--repair, or the repair's own advice after it).
std::string invalidModelsMessage(const MorphRequest& request, core::Pipeline& pipeline);

} // namespace spheremorph::cli
