#pragma once
// The JSON report of a pipeline run, read from the results its store holds (the morph command's
// `--json`; keys listed in its help).
#include "core/common/json.h"
#include "core/pipeline/pipeline.h"

namespace spheremorph::core {

// Adds what the stored results of `pipeline` say to `report`: features_report, spheremap_a,
// spheremap_b, feature_map, merged_vertices, merged_faces, intersections and the merge's counts,
// b_transform (4 rows of 4), a_vertex_to_merged, b_vertex_to_merged. Stages not computed are left out.
// Also path ("rigid" / "linear"), map_distortion (../shared/METRICS.md) and path_stats.
void addPipelineReport(Json& report, Pipeline& pipeline);

// Adds frames_quality (t, flipped, collapsed, volume_ratio, edge_stretch_p99 per written frame,
// ../shared/METRICS.md) and, for a glTF along a path, gltf_key_frames and gltf_key_deviation.
void addExportReport(Json& report, const ExportResult& written);

} // namespace spheremorph::core
