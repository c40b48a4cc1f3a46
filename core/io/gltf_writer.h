#pragma once
// glTF 2.0 writing (one mesh, optional morph targets), used by saveMesh and the morph export.
#include "core/common/progress.h"
#include "core/mesh/mesh.h"

#include <string>
#include <vector>

namespace spheremorph::core {

// A glTF morph target: per-vertex displacements from the base mesh (#V x 3; normals optional).
struct GltfMorphTarget {
  std::string name;
  MatX3d positionDelta;  // #V x 3
  MatX3d normalDelta;    // #V x 3 or empty
};

// Serialises `mesh` (positions, normals, UVs and tangents when present, one primitive per material)
// with `targets` as a glTF 2.0 document; every material's diffuse texture and normal map is embedded
// in the buffer as its base-colour and normal texture when the file is a PNG or a JPEG (the formats
// glTF allows; others are left out). binary=false gives .gltf JSON with an embedded base64 buffer,
// true gives .glb bytes.
// With sequenceSeconds > 0 it also writes an animation of the weights that plays the base mesh,
// then target 1, 2, ... in turn (one weight 1 and the others 0 at evenly spaced key times, blended
// linearly in between) over that many seconds. Throws Error(Cancelled) when `progress` is
// cancelled during the encoding.
std::string encodeGltf(const Mesh& mesh, const std::vector<GltfMorphTarget>& targets, bool binary,
                       Progress& progress = nullProgress(), double sequenceSeconds = 0);

} // namespace spheremorph::core
