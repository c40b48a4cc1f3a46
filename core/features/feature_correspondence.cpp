#include "core/features/feature_correspondence.h"

#include <chrono>
#include <sstream>

namespace spheremorph::core {

namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

FeatureAnalysis computeFeatureAnalysis(const Mesh& mesh, const FeatureAnalysisOptions& options, Progress& progress) {
  FeatureAnalysis a;
  auto stop = [&](Status s, const std::string& m) {
    a.status = s;
    a.message = (mesh.name.empty() ? std::string() : mesh.name + ": ") + m;
    return a;
  };
  auto t = std::chrono::steady_clock::now();
  SubProgress p1(progress, 0.0, 0.3);
  a.concavity = computeConcavity(mesh, options.concavity, p1);
  a.concavitySeconds = since(t);
  if (a.concavity.status != Status::Ok) return stop(a.concavity.status, a.concavity.message);
  t = std::chrono::steady_clock::now();
  SubProgress p2(progress, 0.3, 0.6);
  a.regions = computeFeatureRegions(mesh, a.concavity, options.regions, p2);
  a.regionSeconds = since(t);
  if (a.regions.status != Status::Ok) return stop(a.regions.status, a.regions.message);
  t = std::chrono::steady_clock::now();
  SubProgress p3(progress, 0.6, 0.9);
  a.graph = computeRegionGraph(mesh, a.regions, options.graph, p3);
  a.graphSeconds = since(t);
  if (a.graph.status != Status::Ok) return stop(a.graph.status, a.graph.message);
  t = std::chrono::steady_clock::now();
  SubProgress p4(progress, 0.9, 0.95), p5(progress, 0.95, 1.0);
  a.points = computeFeaturePoints(mesh, a.concavity, options.points, p4);
  a.pointSeconds = since(t);
  if (a.points.status != Status::Ok) return stop(a.points.status, a.points.message);
  t = std::chrono::steady_clock::now();
  a.extremities = findExtremities(mesh, options.extremities, p5);
  a.extremitySeconds = since(t);
  if (progress.cancelled()) return stop(Status::Cancelled, "cancelled");
  std::ostringstream m;
  m << a.graph.reduced.nodes.size() << " regions (" << a.regions.regions.size() << " before reduction), "
    << a.points.points.size() << " feature points, " << a.extremities.vertices.size() << " extremities";
  a.message = m.str();
  return a;
}

Json featureAnalysisJson(const FeatureAnalysis& a, const Mesh& mesh) {
  int hull = 0;
  for (char h : a.concavity.onHull) hull += h;
  Json j = {{"vertices", mesh.vertexCount()},
            {"faces", mesh.faceCount()},
            {"hull_vertices", hull},
            {"hull_faces", static_cast<int>(a.concavity.hullF.rows())},
            {"max_concavity", a.concavity.maxIntensity},
            {"max_concavity_relative", a.concavity.diagonal > 0 ? a.concavity.maxIntensity / a.concavity.diagonal : 0.0},
            {"regions_before_reduction", static_cast<int>(a.regions.regions.size())}};
  Json regions = Json::array();
  const RegionGraph& g = a.graph.reduced;
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    const RegionNode& n = g.nodes[i];
    regions.push_back({{"id", static_cast<int>(i)},
                       {"area_fraction", n.areaFraction},
                       {"vertex_count", n.vertexCount},
                       {"centroid", jsonVector(n.centroid)},
                       {"degree", n.degree}});
  }
  j["regions"] = regions;
  Json edges = Json::array();
  for (const RegionEdge& e : g.edges)
    edges.push_back({{"a", e.a}, {"b", e.b}, {"geodesic", e.geodesic}, {"boundary_length", e.boundaryLength}});
  j["region_edges"] = edges;
  Json pts = Json::array();
  for (const FeaturePoint& p : a.points.points) {
    const int region = p.vertex < static_cast<int>(a.graph.reducedRegions.label.size()) ? a.graph.reducedRegions.label[p.vertex] : -1;
    pts.push_back({{"vertex", p.vertex},
                   {"kind", p.kind == FeaturePointKind::Convex ? "convex" : "concave"},
                   {"intensity", p.intensity},
                   {"region", region},
                   {"position", jsonVector(mesh.V.row(p.vertex).transpose())}});
  }
  j["feature_points"] = pts;
  Json tips = Json::array();
  for (std::size_t i = 0; i < a.extremities.vertices.size(); ++i) {
    const int v = a.extremities.vertices[i];
    tips.push_back({{"vertex", v}, {"persistence", a.extremities.persistence[i]}, {"position", jsonVector(mesh.V.row(v).transpose())}});
  }
  j["extremities"] = tips;
  j["seconds"] = {{"concavity", a.concavitySeconds},
                  {"regions", a.regionSeconds},
                  {"graph", a.graphSeconds},
                  {"points", a.pointSeconds},
                  {"extremities", a.extremitySeconds}};
  return j;
}

namespace {

// The message of a manual pair that names a vertex either model lacks; "" when all are valid.
std::string invalidManualPair(const FeaturePairs& pairs, const Mesh& a, const Mesh& b) {
  for (const FeaturePair& p : pairs.pairs)
    if (p.a < 0 || p.a >= a.vertexCount() || p.b < 0 || p.b >= b.vertexCount())
      return "manual pair (" + std::to_string(p.a) + ", " + std::to_string(p.b) + ") refers to a vertex that does not exist";
  return "";
}

// The automatic pairs and how they were found.
struct AutoPairs {
  FeaturePairs pairs;
  double rotationDeg = 0;  // of the extremity pairs against the alignment
  bool fellBack = false;   // ... too much: the feature points were paired instead
};

// The extremity pairs, or the feature points' when asked for or when the extremity pairs turn B
// against the alignment (r: the analyses and the alignment so far).
AutoPairs automaticPairs(const Mesh& a, const Mesh& b, const FeatureCorrespondenceResult& r, const RegionMatching& matching,
                         const FeaturePairs& tips, const FeatureCorrespondenceOptions& options) {
  AutoPairs out;
  if (options.pairMethod == AutoPairMethod::Extremities) {
    out.pairs = tips;
    out.rotationDeg = pairRotationDeg(a, b, out.pairs, r.bTransform);
    out.fellBack = !(out.rotationDeg <= options.extremityPairing.maxRotationDeg);
    if (!out.fellBack) return out;
    logTo(options.log, LogLevel::Warning,
          "features: the extremity pairs turn B by " + std::to_string(static_cast<int>(std::lround(out.rotationDeg))) +
              " degrees against the alignment; pairing the feature points instead");
  }
  out.pairs = computeFeaturePointPairs(a, r.analysisA.points, r.analysisA.graph.reducedRegions, b, r.analysisB.points,
                                       r.analysisB.graph.reducedRegions, matching, r.bTransform, options.pairing);
  return out;
}

// The points the alignment should bring together (AlignmentOptions::guideA, guideB): the enabled
// manual pairs when there are three or more, else the extremity pairs when there are at least
// minGuidePairs; none otherwise. Returns which ("manual", "extremity" or "").
std::string setGuide(AlignmentOptions& ao, const Mesh& a, const Mesh& b, const FeaturePairs& manual, const FeaturePairs& tips,
                     int minGuidePairs) {
  std::vector<const FeaturePair*> use;
  for (const FeaturePair& p : manual.pairs)
    if (p.enabled) use.push_back(&p);
  std::string which = "manual";
  if (use.size() < 3) {
    use.clear();
    which = "extremity";
    if (static_cast<int>(tips.pairs.size()) >= minGuidePairs)
      for (const FeaturePair& p : tips.pairs) use.push_back(&p);
  }
  if (use.empty()) return "";
  ao.guideA.resize(static_cast<Eigen::Index>(use.size()), 3);
  ao.guideB.resize(static_cast<Eigen::Index>(use.size()), 3);
  for (std::size_t i = 0; i < use.size(); ++i) {
    ao.guideA.row(static_cast<Eigen::Index>(i)) = a.V.row(use[i]->a);
    ao.guideB.row(static_cast<Eigen::Index>(i)) = b.V.row(use[i]->b);
  }
  return which;
}

} // namespace

FeatureCorrespondenceResult computeFeatureCorrespondence(const Mesh& a, const Mesh& b,
                                                         const FeatureCorrespondenceOptions& options, Progress& progress) {
  if (std::string bad = invalidManualPair(options.manualPairs, a, b); !bad.empty()) {
    FeatureCorrespondenceResult r;
    r.status = Status::BadInput;
    r.message = bad;
    return r;
  }
  SubProgress pa(progress, 0.0, 0.25), pb(progress, 0.25, 0.5), rest(progress, 0.5, 1.0);
  const FeatureAnalysis analysisA = computeFeatureAnalysis(a, options.analysis, pa);
  FeatureAnalysis analysisB;
  if (analysisA.status == Status::Ok) analysisB = computeFeatureAnalysis(b, options.analysis, pb);
  return computeFeatureCorrespondence(a, analysisA, b, analysisB, options, rest);
}

FeatureCorrespondenceResult computeFeatureCorrespondence(const Mesh& a, const FeatureAnalysis& analysisA, const Mesh& b,
                                                         const FeatureAnalysis& analysisB,
                                                         const FeatureCorrespondenceOptions& options, Progress& progress) {
  FeatureCorrespondenceResult r;
  auto stop = [&](Status s, const std::string& m) {
    r.status = s;
    r.message = m;
    return r;
  };
  if (std::string bad = invalidManualPair(options.manualPairs, a, b); !bad.empty()) return stop(Status::BadInput, bad);
  r.analysisA = analysisA;
  if (r.analysisA.status != Status::Ok) return stop(r.analysisA.status, r.analysisA.message);
  r.analysisB = analysisB;
  if (r.analysisB.status != Status::Ok) return stop(r.analysisB.status, r.analysisB.message);
  logTo(options.log, LogLevel::Info, "features: A " + r.analysisA.message + "; B " + r.analysisB.message);

  const RegionGraph& ga = r.analysisA.graph.reduced;
  const RegionGraph& gb = r.analysisB.graph.reduced;
  const FeatureRegions& ra = r.analysisA.graph.reducedRegions;
  const FeatureRegions& rb = r.analysisB.graph.reducedRegions;
  // The extremity pairs do not depend on the alignment: found first, they can guide it.
  auto t = std::chrono::steady_clock::now();
  FeaturePairs tips;
  if (options.autoPairs && options.pairMethod == AutoPairMethod::Extremities)
    tips = pairExtremities(a, r.analysisA.extremities, b, r.analysisB.extremities, options.extremityPairing);
  const double tipSeconds = since(t);
  t = std::chrono::steady_clock::now();
  RegionMatching matching;
  if (options.align) {
    AlignmentOptions ao = options.alignment;
    if (!ao.log) ao.log = options.log;
    const std::string guide = setGuide(ao, a, b, options.manualPairs, tips, options.extremityPairing.minGuidePairs);
    SubProgress pal(progress, 0.0, 0.9);
    r.alignment = computeAlignment(a, ga, ra, b, gb, rb, ao, pal);
    if (r.alignment.status != Status::Ok) return stop(r.alignment.status, r.alignment.message);
    r.bTransform = r.alignment.transform;
    matching = r.alignment.matching;
    logTo(options.log, LogLevel::Info, "features: " + r.alignment.message);
    if (r.alignment.chosenByGuide)
      logTo(options.log, LogLevel::Info,
            "features: the alignment follows the " + guide + " pairs: the closest fit of the surfaces is turned " +
                std::to_string(static_cast<int>(std::lround(r.alignment.guideTurnDeg))) + " degrees from them");
    else if (r.alignment.ambiguous)
      logTo(options.log, LogLevel::Warning,
            "features: the alignment is uncertain: a pose of B turned " +
                std::to_string(static_cast<int>(std::lround(r.alignment.runnerUpTurnDeg))) +
                " degrees fits the surface almost as well; if the morph turns B round, give a few pairs by hand");
  } else {
    matching = computeRegionMatching(ga, gb, Eigen::Matrix4d::Identity(), {}, options.alignment.matching);
    r.alignment.matching = matching;
  }
  const double alignSeconds = since(t);
  if (progress.cancelled()) return stop(Status::Cancelled, "cancelled");

  t = std::chrono::steady_clock::now();
  r.pairs = options.manualPairs;
  for (FeaturePair& p : r.pairs.pairs) p.origin = PairOrigin::Manual;
  int autoCount = 0;
  AutoPairs autos;
  if (options.autoPairs) {
    autos = automaticPairs(a, b, r, matching, tips, options);
    for (const FeaturePair& p : autos.pairs.pairs) {
      // A vertex already given a manual partner keeps it.
      bool taken = false;
      for (const FeaturePair& m : options.manualPairs.pairs) taken = taken || m.a == p.a || m.b == p.b;
      if (taken) continue;
      r.pairs.pairs.push_back(p);
      ++autoCount;
    }
  }
  const double pairSeconds = tipSeconds + since(t);

  int matched = 0;
  for (int m : matching.matchOfB) matched += m >= 0;
  Json transform = Json::array();
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) transform.push_back(r.bTransform(i, k));
  r.report = {{"regions", {{"a", static_cast<int>(ga.nodes.size())}, {"b", static_cast<int>(gb.nodes.size())}}},
              {"regions_full",
               {{"a", static_cast<int>(r.analysisA.regions.regions.size())}, {"b", static_cast<int>(r.analysisB.regions.regions.size())}}},
              {"matched_regions", matched},
              {"unmatched_regions_a", matching.unmatchedA},
              {"unmatched_regions_b", matching.unmatchedB},
              {"feature_points",
               {{"a", static_cast<int>(r.analysisA.points.points.size())}, {"b", static_cast<int>(r.analysisB.points.points.size())}}},
              {"extremities",
               {{"a", static_cast<int>(r.analysisA.extremities.vertices.size())},
                {"b", static_cast<int>(r.analysisB.extremities.vertices.size())}}},
              {"pairs",
               {{"method", autoPairMethodName(autos.fellBack ? AutoPairMethod::FeaturePoints : options.pairMethod)},
                {"extremity_rotation_deg", autos.rotationDeg},
                {"extremities_rejected", autos.fellBack},
                {"auto", autoCount}, {"manual", static_cast<int>(options.manualPairs.pairs.size())}, {"enabled", r.pairs.enabledCount()}}},
              {"alignment",
               {{"enabled", options.align},
                {"transform", transform},
                {"scale", r.alignment.scale},
                {"rms_distance", r.alignment.rmsDistance},
                {"hypotheses", r.alignment.hypotheses},
                {"chosen_hypothesis", r.alignment.chosenHypothesis},
                {"score", r.alignment.score},
                {"runner_up_score", r.alignment.runnerUpScore},
                {"runner_up_turn_deg", r.alignment.runnerUpTurnDeg},
                {"ambiguous", r.alignment.ambiguous},
                {"from_region_centroids", r.alignment.fromRegionCentroids},
                {"chosen_by_pairs", r.alignment.chosenByGuide},
                {"pairs_turn_deg", r.alignment.guideTurnDeg}}},
              {"seconds",
               {{"concavity", r.analysisA.concavitySeconds + r.analysisB.concavitySeconds},
                {"regions", r.analysisA.regionSeconds + r.analysisB.regionSeconds},
                {"graph", r.analysisA.graphSeconds + r.analysisB.graphSeconds},
                {"points", r.analysisA.pointSeconds + r.analysisB.pointSeconds},
                {"extremities", r.analysisA.extremitySeconds + r.analysisB.extremitySeconds},
                {"alignment", alignSeconds},
                {"pairing", pairSeconds}}}};
  std::ostringstream m;
  m << ga.nodes.size() << " and " << gb.nodes.size() << " regions, " << matched << " matched (" << matching.unmatchedB
    << " of B unmatched), " << r.pairs.pairs.size() << " pairs (" << autoCount << " automatic)";
  r.message = m.str();
  progress.report(1.0, "feature correspondence");
  return r;
}

FeatureMapResult computeFeatureCorrespondenceMap(const MatX3i& FB, const MatX3d& sphereA, const MatX3d& sphereB,
                                                 const FeaturePairs& pairs, const FeatureCorrespondenceOptions& options,
                                                 Progress& progress) {
  FeatureMapOptions mo = options.map;
  mo.epsilonDeg = options.epsilonDeg;
  if (!mo.log) mo.log = options.log;
  return computeFeatureMap(FB, sphereB, sphereA, pairs, mo, progress);
}

Json featureMapReportJson(const FeatureMapResult& r, const FeaturePairs& pairs, double epsilonDeg) {
  Json unreachable = Json::array();
  for (int i : r.unreachable) {
    const FeaturePair& p = pairs.pairs[i];
    unreachable.push_back({{"a", p.a}, {"b", p.b}, {"name", p.name}, {"angle_deg", r.afterDeg[i]}});
  }
  return {{"status", statusName(r.status)},
          {"epsilon_deg", epsilonDeg},
          {"pairs_used", r.pairsUsed},
          {"mean_angle_before_deg", r.meanBeforeDeg},
          {"max_angle_before_deg", r.maxBeforeDeg},
          {"mean_angle_rotated_deg", r.meanStartDeg},
          {"max_angle_rotated_deg", r.maxStartDeg},
          {"mean_angle_after_deg", r.meanAfterDeg},
          {"max_angle_after_deg", r.maxAfterDeg},
          {"solver", featureMapSolverName(r.solver)},
          {"objective", r.objective},
          {"iterations", r.iterations},
          {"converged", r.converged},
          {"flipped", r.flipped},
          {"degenerate", r.degenerate},
          {"max_edge_change_deg", r.maxEdgeChangeDeg},
          {"unreachable_manual_pairs", unreachable},
          {"seconds", r.seconds},
          {"message", r.message}};
}

} // namespace spheremorph::core
