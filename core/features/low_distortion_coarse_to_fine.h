#pragma once
// The low-distortion map solved on simplified models first (issues 13 and 17): on a few thousand
// vertices a leg is a few triangles and turning it costs one Newton step, and each step is cheap.
#include "core/features/low_distortion_map.h"

namespace spheremorph::core {

// Simplifies both models on their sphere maps to about options.coarseMeshVertices vertices, keeping
// the paired vertices (simplifyOnSphere), runs computeLowDistortionMap there, carries both moved
// maps back to the full models (prolongSphereMap), where the pairs are then already exact, and
// relaxes them there with options.fineRelaxIterations steps a pass. The arguments are those of
// computeLowDistortionMap(), whose pairs have been checked; computeLowDistortionMap() calls this
// when both models are over twice that size.
LowDistortionMapResult coarseToFineLowDistortionMap(const MatX3d& VA, const MatX3i& FA, const MatX3d& sphereA,
                                                    const MatX3d& VB, const MatX3i& FB, const MatX3d& startB,
                                                    const FeaturePairs& pairs, const LowDistortionMapOptions& options,
                                                    Progress& progress);

} // namespace spheremorph::core
