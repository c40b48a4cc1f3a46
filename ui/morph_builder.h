#pragma once
// Packs a merged mesh (core) into the GPU morph layer's data; runs in the controller's worker.
#include "core/merge/merged_mesh.h"
#include "core/morph/path_key_frames.h"
#include "ui/morph_data.h"

namespace spheremorph::ui {

// Copies VA/VB, NA/NB, UVA/UVB, TA/TB and the common sphere points of `merged` into float arrays
// and loads each model's diffuse texture and normal map (the first material that has one;
// missing files leave the flat colour). The display transform is the identity.
MorphData morphDataFromMerged(const core::MergedMesh& merged);

// The same with the key frames of a rigid path (none when `keys` is empty).
MorphData morphDataFromMerged(const core::MergedMesh& merged, const core::PathKeyFrames& keys);

} // namespace spheremorph::ui
