#pragma once
// The morph itself (thesis §2.3): linear interpolation between the merged mesh's two embeddings.
#include "core/merge/merged_mesh.h"
#include "core/mesh/mesh.h"
#include "core/morph/morph_path.h"

namespace spheremorph::core {

// The CPU reference of the morph at t in [0, 1]: V(t) = (1-t)·VA + t·VB, normals interpolated and
// renormalised, texture coordinates and tangents interpolated (a model without them contributes
// the other's), materials and texture of A before t = 0.5 and of B from then on. The GPU shader
// must agree with this.
Mesh interpolateMorph(const MergedMesh& merged, double t);

// The morph at t along `path` (positions and normals from MorphPath; every other attribute as
// interpolateMorph), or the linear morph when `path` is null. Throws Error(BadInput) when t is
// outside [0, 1].
Mesh morphFrame(const MergedMesh& merged, const MorphPath* path, double t);

} // namespace spheremorph::core
