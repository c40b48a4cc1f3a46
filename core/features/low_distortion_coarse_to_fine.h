#pragma once
// The low-distortion map solved on simplified models first (issues 13 and 17): on a few thousand
// vertices a leg is a few triangles and turning it costs one Newton step, and each step is cheap.
#include "core/features/low_distortion_map.h"

namespace spheremorph::core {

// The first of options.coarseMeshVertices that both models (nva, nvb vertices) exceed twice
// over; 0 when there is none or a model has fewer than options.coarseToFineFrom (the single level).
int coarseMeshLevel(const LowDistortionMapOptions& options, Eigen::Index nva, Eigen::Index nvb);

// Simplifies both models on their sphere maps to about coarseMeshLevel() vertices, keeping the
// paired vertices (simplifyOnSphere), runs computeLowDistortionMap there with the smaller levels
// (and, if it went through one, without them: the lower energy both ways is kept), carries both
// moved maps back to the full models (prolongSphereMap), where the pairs are then already exact,
// and relaxes them there with options.fineRelaxIterations steps a pass. The arguments are those
// of computeLowDistortionMap(), whose pairs have been checked; computeLowDistortionMap() calls
// this when coarseMeshLevel() is not 0.
LowDistortionMapResult coarseToFineLowDistortionMap(const MatX3d& VA, const MatX3i& FA, const MatX3d& sphereA,
                                                    const MatX3d& VB, const MatX3i& FB, const MatX3d& startB,
                                                    const FeaturePairs& pairs, const LowDistortionMapOptions& options,
                                                    Progress& progress);

} // namespace spheremorph::core
