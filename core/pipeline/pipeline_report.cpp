#include "core/pipeline/pipeline_report.h"

#include "core/morph/map_distortion.h"

namespace spheremorph::core {

namespace {

Json intArray(const std::vector<int>& v) {
  Json a = Json::array();
  for (int x : v) a.push(x);
  return a;
}

Json matrixRows(const Eigen::Matrix4d& M) {
  Json rows = Json::array();
  for (int r = 0; r < 4; ++r) {
    Json row = Json::array();
    for (int c = 0; c < 4; ++c) row.push(M(r, c));
    rows.push(row);
  }
  return rows;
}

Json distanceJson(const TwoSidedDistance& d) {
  return Json::object()
      .set("to_model_max", d.toModel.max).set("to_model_mean", d.toModel.mean)
      .set("from_model_max", d.fromModel.max).set("from_model_mean", d.fromModel.mean);
}

// The compact merged mesh's counts and its measured two-sided distances (fractions of each diagonal).
Json compactionJson(const CompactStats& c) {
  return Json::object()
      .set("compacted", c.compacted).set("faces_before", c.facesBefore).set("faces_after", c.facesAfter)
      .set("vertices_before", c.verticesBefore).set("vertices_after", c.verticesAfter)
      .set("attempts", c.attempts).set("envelope", c.envelope).set("seconds", c.seconds)
      .set("simplify_seconds", c.simplifySeconds).set("measure_seconds", c.measureSeconds)
      .set("distance_a", distanceJson(c.onA)).set("distance_b", distanceJson(c.onB));
}

void addMerge(Json& report, const MergeResult& merged) {
  const MergedMesh& m = merged.merged;
  const MergeStats& s = merged.stats;
  const std::pair<const char*, int> counts[] = {
      {"merged_vertices", m.vertexCount()},          {"merged_faces", m.faceCount()},
      {"intersections", m.intersections},            {"shared_vertices", s.sharedVertices},
      {"a_vertices_on_b_edges", s.aVerticesOnBEdges}, {"b_vertices_on_a_edges", s.bVerticesOnAEdges},
      {"shared_edge_pieces", s.sharedEdgePieces},    {"sphere_degenerate_faces", s.sphereDegenerateFaces}};
  for (const auto& [name, value] : counts) report.set(name, value);
  report.set("a_vertex_to_merged", intArray(m.aVertexToMerged)).set("b_vertex_to_merged", intArray(m.bVertexToMerged));
  if (merged.compaction) report.set("compaction", compactionJson(*merged.compaction));
}

Json distortionJson(const MergedMesh& m) {
  const MapDistortion d = measureMapDistortion(m.VA, m.VB, m.F);
  return Json::object().set("mean", d.mean).set("p50", d.p50).set("p95", d.p95).set("p99", d.p99).set("area_over_10", d.areaOver10);
}

Json pathStatsJson(const MorphPathStats& s) {
  return Json::object()
      .set("rigid_faces", s.rigidFaces)
      .set("following_faces", s.followingFaces)
      .set("max_turn_deg", s.maxTurnDeg)
      .set("condition_estimate", s.conditionEstimate)
      .set("end_residual", s.endResidual)
      .set("rotation_seconds", s.rotationSeconds)
      .set("factor_seconds", s.factorSeconds)
      .set("check_seconds", s.checkSeconds);
}

// The low-distortion map's figures and every pair's final angle on the sphere.
Json lowDistortionJson(const LowDistortionMapResult& r, const FeaturePairs& pairs) {
  Json each = Json::array(), unmet = Json::array();
  for (std::size_t i = 0; i < pairs.pairs.size(); ++i) {
    const FeaturePair& p = pairs.pairs[i];
    Json row = Json::object().set("a", p.a).set("b", p.b).set("name", p.name).set("origin", pairOriginName(p.origin));
    row.set("enabled", p.enabled);
    if (p.enabled && i < r.pairAngleRad.size()) row.set("angle_rad", r.pairAngleRad[i]);
    each.push(row);
  }
  for (const UnmetPair& u : r.unmet) {
    const FeaturePair& p = pairs.pairs[u.index];
    unmet.push(Json::object().set("a", p.a).set("b", p.b).set("name", p.name).set("angle_deg", u.angleDeg).set("reason", u.reason));
  }
  return Json::object()
      .set("status", statusName(r.status))
      .set("message", r.message)
      .set("pairs_used", r.pairsUsed)
      .set("energy_start", r.energyStart)
      .set("energy_end", r.energyEnd)
      .set("iterations", r.iterations)
      .set("seconds", r.seconds)
      .set("flipped", r.flipped)
      .set("degenerate", r.degenerate)
      .set("pairs", each)
      .set("unmet_pairs", unmet);
}

} // namespace

void addExportReport(Json& report, const ExportResult& written) {
  Json quality = Json::array();
  for (const FrameQuality& q : written.quality)
    quality.push(Json::object()
                     .set("t", q.t)
                     .set("flipped", q.flipped)
                     .set("collapsed", q.collapsed)
                     .set("volume_ratio", q.volumeRatio)
                     .set("edge_stretch_p99", q.edgeStretchP99));
  report.set("frames_quality", quality);
  if (written.keyDeviation > 0)
    report.set("gltf_key_frames", static_cast<int>(written.quality.size())).set("gltf_key_deviation", written.keyDeviation);
}

void addPipelineReport(Json& report, Pipeline& pipeline) {
  const PipelineStore& store = *pipeline.store();
  const StageKeys& k = pipeline.keys();
  Eigen::Matrix4d bTransform = Eigen::Matrix4d::Identity();
  if (pipeline.featuresOn()) {
    const auto c = store.find<FeatureCorrespondenceResult>(StageId::Correspondence, k.correspondence);
    if (c && c->status == Status::Ok) {
      report.set("features_report", c->report);
      bTransform = c->bTransform;
    }
  }
  const Mesh* mapped[2] = {pipeline.inputs().models[0].mesh.get(), nullptr};
  const auto aligned = store.find<Mesh>(StageId::Correspondence, k.alignedB);
  mapped[1] = pipeline.featuresOn() ? aligned.get() : pipeline.inputs().models[1].mesh.get();
  const char* sphereKeys[2] = {"spheremap_a", "spheremap_b"};
  for (int i = 0; i < 2; ++i)
    if (const auto m = store.find<SphereMapResult>(StageId::SphereMap, k.sphere[i]); m && mapped[i])
      report.set(sphereKeys[i], sphereMapReportJson(*m, *mapped[i]));
  const auto inter = store.find<InterSurfaceMapResult>(StageId::InterSurfaceMap, k.interSurface);
  report.set("map", interSurfaceMethodName(pipeline.inputs().options.map));
  if (inter && inter->lowDistortionUsed) report.set("low_distortion_map", lowDistortionJson(inter->lowDistortion, inter->pairs));
  if (inter && inter->featureMapUsed)
    report.set("feature_map", featureMapReportJson(inter->featureMap, inter->pairs, pipeline.inputs().options.featureEpsilonDeg));
  if (const auto merged = store.find<MergeResult>(StageId::Merge, k.merge); merged && merged->status == Status::Ok) {
    addMerge(report, *merged);
    report.set("b_transform", matrixRows(bTransform));
    report.set("map_distortion", distortionJson(merged->merged));
  }
  report.set("path", pathMethodName(pipeline.inputs().options.path));
  if (const auto path = store.find<MorphPathResult>(StageId::MorphPath, k.morphPath); path && path->status == Status::Ok)
    report.set("path_stats", pathStatsJson(path->stats));
}

} // namespace spheremorph::core
