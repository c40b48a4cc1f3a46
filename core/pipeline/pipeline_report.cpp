#include "core/pipeline/pipeline_report.h"

#include "core/morph/map_distortion.h"

namespace spheremorph::core {

namespace {

Json matrixRows(const Eigen::Matrix4d& M) {
  Json rows = Json::array();
  for (int r = 0; r < 4; ++r) {
    Json row = Json::array();
    for (int c = 0; c < 4; ++c) row.push_back(M(r, c));
    rows.push_back(std::move(row));
  }
  return rows;
}

Json distanceJson(const TwoSidedDistance& d) {
  return {{"to_model_max", d.toModel.max}, {"to_model_mean", d.toModel.mean},
          {"from_model_max", d.fromModel.max}, {"from_model_mean", d.fromModel.mean}};
}

// The compact merged mesh's counts and its measured two-sided distances (fractions of each diagonal).
Json compactionJson(const CompactStats& c) {
  return {{"compacted", c.compacted}, {"faces_before", c.facesBefore}, {"faces_after", c.facesAfter},
          {"vertices_before", c.verticesBefore}, {"vertices_after", c.verticesAfter},
          {"attempts", c.attempts}, {"envelope", c.envelope}, {"seconds", c.seconds},
          {"simplify_seconds", c.simplifySeconds}, {"measure_seconds", c.measureSeconds},
          {"distance_a", distanceJson(c.onA)}, {"distance_b", distanceJson(c.onB)}};
}

void addMerge(Json& report, const MergeResult& merged) {
  const MergedMesh& m = merged.merged;
  const MergeStats& s = merged.stats;
  const std::pair<const char*, int> counts[] = {
      {"merged_vertices", m.vertexCount()},          {"merged_faces", m.faceCount()},
      {"intersections", m.intersections},            {"shared_vertices", s.sharedVertices},
      {"a_vertices_on_b_edges", s.aVerticesOnBEdges}, {"b_vertices_on_a_edges", s.bVerticesOnAEdges},
      {"shared_edge_pieces", s.sharedEdgePieces},    {"sphere_degenerate_faces", s.sphereDegenerateFaces}};
  for (const auto& [name, value] : counts) report[name] = value;
  report["a_vertex_to_merged"] = m.aVertexToMerged;
  report["b_vertex_to_merged"] = m.bVertexToMerged;
  if (merged.compaction) report["compaction"] = compactionJson(*merged.compaction);
  if (merged.relaxation) report["overlay_relaxation"] = Json{{"moves", merged.relaxation->moves}, {"seconds", merged.relaxation->seconds}};
}

Json distortionJson(const MergedMesh& m) {
  const MapDistortion d = measureMapDistortion(m.VA, m.VB, m.F);
  return {{"mean", d.mean}, {"p50", d.p50}, {"p95", d.p95}, {"p99", d.p99}, {"area_over_10", d.areaOver10}};
}

// One object per part turned over half a turn (turned_patches.h).
Json turnedPatchesJson(const std::vector<TurnedPatch>& patches) {
  Json out = Json::array();
  for (const TurnedPatch& p : patches)
    out.push_back({{"area", p.area}, {"faces", p.faces}, {"max_turn_deg", p.maxTurnDeg},
                   {"centroid_a", jsonVector(p.centroidA)}, {"centroid_b", jsonVector(p.centroidB)}});
  return out;
}

Json pathStatsJson(const MorphPathStats& s) {
  return {{"rigid_faces", s.rigidFaces},
          {"following_faces", s.followingFaces},
          {"max_turn_deg", s.maxTurnDeg},
          {"over_half_turn_area", s.overHalfTurnArea},
          {"turned_over_parts", turnedPatchesJson(s.turnedPatches)},
          {"condition_estimate", s.conditionEstimate},
          {"end_residual", s.endResidual},
          {"rotation_seconds", s.rotationSeconds},
          {"factor_seconds", s.factorSeconds},
          {"check_seconds", s.checkSeconds}};
}

// The low-distortion map's figures and every pair's final angle on the sphere.
Json lowDistortionJson(const LowDistortionMapResult& r, const FeaturePairs& pairs) {
  Json each = Json::array(), unmet = Json::array();
  for (std::size_t i = 0; i < pairs.pairs.size(); ++i) {
    const FeaturePair& p = pairs.pairs[i];
    Json row = {{"a", p.a}, {"b", p.b}, {"name", p.name}, {"origin", pairOriginName(p.origin)}, {"enabled", p.enabled}};
    if (p.enabled && i < r.pairAngleRad.size()) row["angle_rad"] = r.pairAngleRad[i];
    each.push_back(std::move(row));
  }
  for (const UnmetPair& u : r.unmet) {
    const FeaturePair& p = pairs.pairs[u.index];
    unmet.push_back({{"a", p.a}, {"b", p.b}, {"name", p.name}, {"angle_deg", u.angleDeg}, {"reason", u.reason}});
  }
  return {{"status", statusName(r.status)},
          {"message", r.message},
          {"pairs_used", r.pairsUsed},
          {"energy_start", r.energyStart},
          {"energy_end", r.energyEnd},
          {"iterations", r.iterations},
          {"coarse_pulls", r.coarsePulls},
          {"coarse_mesh",
           {{"vertices_a", r.coarseMesh.verticesA},
            {"vertices_b", r.coarseMesh.verticesB},
            {"iterations", r.coarseMesh.iterations},
            {"fallbacks", r.coarseMesh.fallbacks},
            {"fine_relaxed", r.coarseMesh.fineRelaxed},
            {"levels", r.coarseMesh.levels}}},
          {"seconds", r.seconds},
          {"flipped", r.flipped},
          {"degenerate", r.degenerate},
          {"pairs", each},
          {"unmet_pairs", unmet}};
}

} // namespace

void addExportReport(Json& report, const ExportResult& written) {
  Json quality = Json::array();
  for (const FrameQuality& q : written.quality)
    quality.push_back({{"t", q.t},
                       {"flipped", q.flipped},
                       {"collapsed", q.collapsed},
                       {"volume_ratio", q.volumeRatio},
                       {"edge_stretch_p99", q.edgeStretchP99}});
  report["frames_quality"] = quality;
  if (written.keyDeviation > 0) {
    report["gltf_key_frames"] = static_cast<int>(written.quality.size());
    report["gltf_key_deviation"] = written.keyDeviation;
  }
}

void addPipelineReport(Json& report, Pipeline& pipeline) {
  const PipelineStore& store = *pipeline.store();
  const StageKeys& k = pipeline.keys();
  Eigen::Matrix4d bTransform = Eigen::Matrix4d::Identity();
  if (pipeline.byIndex()) {
    bTransform = pipeline.bTransform(nullProgress());  // a fit by index: cheap
  } else if (pipeline.featuresOn()) {
    const auto c = store.find<FeatureCorrespondenceResult>(StageId::Correspondence, k.correspondence);
    if (c && c->status == Status::Ok) {
      report["features_report"] = c->report;
      bTransform = c->bTransform;
    }
  }
  const Mesh* mapped[2] = {pipeline.inputs().models[0].mesh.get(), nullptr};
  const auto aligned = store.find<Mesh>(StageId::Correspondence, k.alignedB);
  mapped[1] = pipeline.featuresOn() ? aligned.get() : pipeline.inputs().models[1].mesh.get();
  const char* sphereKeys[2] = {"spheremap_a", "spheremap_b"};
  for (int i = 0; i < (pipeline.byIndex() ? 1 : 2); ++i)  // (by index, B's map is A's)
    if (const auto m = store.find<SphereMapResult>(StageId::SphereMap, k.sphere[i]); m && mapped[i])
      report[sphereKeys[i]] = sphereMapReportJson(*m, *mapped[i]);
  const auto inter = store.find<InterSurfaceMapResult>(StageId::InterSurfaceMap, k.interSurface);
  report["map"] = inter && inter->byIndex ? "by-index" : interSurfaceMethodName(pipeline.inputs().options.map);
  if (inter && inter->lowDistortionUsed) report["low_distortion_map"] = lowDistortionJson(inter->lowDistortion, inter->pairs);
  if (inter && inter->featureMapUsed)
    report["feature_map"] = featureMapReportJson(inter->featureMap, inter->pairs, pipeline.inputs().options.featureEpsilonDeg);
  if (const auto merged = store.find<MergeResult>(StageId::Merge, k.merge); merged && merged->status == Status::Ok) {
    addMerge(report, *merged);
    report["b_transform"] = matrixRows(bTransform);
    report["map_distortion"] = distortionJson(merged->merged);
  }
  report["path"] = pathMethodName(pipeline.inputs().options.path);
  if (const auto path = store.find<MorphPathResult>(StageId::MorphPath, k.morphPath); path && path->status == Status::Ok)
    report["path_stats"] = pathStatsJson(path->stats);
}

} // namespace spheremorph::core
