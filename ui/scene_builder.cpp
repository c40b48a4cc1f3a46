#include "ui/scene_builder.h"

#include "ui/mesh_viewer.h"
#include "ui/pipeline_controller.h"

#include <QCoreApplication>
#include <algorithm>

namespace spheremorph::ui {

namespace {


bool sphereMatches(const SceneInputs& in, int slot) {
  return in.models[slot] && in.spheres[slot] && in.spheres[slot]->map.sphere.rows() == in.models[slot]->mesh.vertexCount();
}

bool analysisMatches(const SceneInputs& in) {
  return in.models[0] && in.models[1] && in.correspondence && in.correspondence->status == core::Status::Ok &&
         in.correspondence->analysisA.concavity.normalised.size() == in.models[0]->mesh.vertexCount() &&
         in.correspondence->analysisB.concavity.normalised.size() == in.models[1]->mesh.vertexCount();
}

// Side-by-side placement of a shown mesh: scaled to radius 1, A left and B right of the origin.
QMatrix4x4 sidePlacement(const core::Mesh& shown, int slot) {
  return normalisingTransform(shown.V, QVector3D(slot == 0 ? -1.1f : 1.1f, 0.0f, 0.0f));
}

// Side-by-side placement of a model as loaded.
QMatrix4x4 sideTransform(const SceneInputs& in, int slot) { return sidePlacement(in.models[slot]->mesh, slot); }

// How the analysis views (hull distance, regions, feature pairs) show a model: B moved into A's
// frame by the automatic alignment (thesis §3.2, Algorithm 4), so both face the same way and
// corresponding parts sit side by side. The stored model stays as loaded; without a
// correspondence B is shown as it is.
Eigen::Matrix4d shownAlignment(const SceneInputs& in, int slot) {
  if (slot == 0 || !in.correspondence || in.correspondence->status != core::Status::Ok) return Eigen::Matrix4d::Identity();
  return in.correspondence->bTransform;
}

// The model in `slot` as the analysis views show it (see shownAlignment()).
core::Mesh shownMesh(const SceneInputs& in, int slot) {
  return core::transformedMesh(in.models[slot]->mesh, shownAlignment(in, slot));
}

void addModel(MeshViewer& viewer, const ModelState& model, int slot, const QMatrix4x4& transform) {
  viewer.setSurface(modelLayerName(slot), model.surface, transform);
}

void addSphere(MeshViewer& viewer, const SceneInputs& in, int slot, const QMatrix4x4& transform) {
  viewer.setSurface(slot == 0 ? QStringLiteral("sphere A") : QStringLiteral("sphere B"), in.spheres[slot]->surface, transform);
}

QVector3D vertexAt(const core::Mesh& mesh, int v) {
  return QVector3D(static_cast<float>(mesh.V(v, 0)), static_cast<float>(mesh.V(v, 1)), static_cast<float>(mesh.V(v, 2)));
}

void push(std::vector<float>& out, const QVector3D& p) {
  out.push_back(p.x());
  out.push_back(p.y());
  out.push_back(p.z());
}

void push(std::vector<float>& out, const QColor& c) {
  out.push_back(static_cast<float>(c.redF()));
  out.push_back(static_cast<float>(c.greenF()));
  out.push_back(static_cast<float>(c.blueF()));
}

void addRegions(MeshViewer& viewer, const SceneInputs& in) {
  for (int slot = 0; slot < 2; ++slot) {
    const auto& analysis = slot == 0 ? in.correspondence->analysisA : in.correspondence->analysisB;
    const core::Mesh mesh = shownMesh(in, slot);
    const Eigen::Matrix4d align = shownAlignment(in, slot);
    const auto& labels = analysis.graph.reducedRegions.label;
    SurfaceData s = surfaceFromMesh(mesh, QColor(200, 200, 200));
    for (int v = 0; v < mesh.vertexCount() && v < static_cast<int>(labels.size()); ++v) {
      const QColor c = categoryColor(labels[static_cast<std::size_t>(v)]);
      for (int k = 0; k < 3; ++k) s.colors[3 * static_cast<std::size_t>(v) + static_cast<std::size_t>(k)] = static_cast<float>(k == 0 ? c.redF() : k == 1 ? c.greenF() : c.blueF());
    }
    const QMatrix4x4 t = sidePlacement(mesh, slot);
    s.transform = t;
    viewer.setSurface(modelLayerName(slot), std::move(s));
    // The reduced region graph: nodes at the regions' centroid vertices, edges between adjacent regions.
    const auto& graph = analysis.graph.reduced;
    PointData nodes;
    nodes.size = 12.0f;
    nodes.onTop = true;
    nodes.transform = t;
    std::vector<QVector3D> at(graph.nodes.size());
    for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
      const auto& node = graph.nodes[i];
      const Eigen::Vector3d c = (align * node.centroid.homogeneous()).head<3>();
      at[i] = node.centroidVertex >= 0 ? vertexAt(mesh, node.centroidVertex)
                                       : QVector3D(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()));
      push(nodes.positions, at[i]);
      push(nodes.colors, QColor(250, 250, 250));
    }
    LineData edges;
    edges.width = 2.5f;
    edges.onTop = true;
    edges.transform = t;
    for (const auto& e : graph.edges) {
      if (e.a < 0 || e.b < 0 || e.a >= static_cast<int>(at.size()) || e.b >= static_cast<int>(at.size())) continue;
      push(edges.positions, at[static_cast<std::size_t>(e.a)]);
      push(edges.positions, at[static_cast<std::size_t>(e.b)]);
      push(edges.colors, QColor(255, 255, 255));
      push(edges.colors, QColor(255, 255, 255));
    }
    const QString suffix = slot == 0 ? QStringLiteral(" A") : QStringLiteral(" B");
    viewer.setLines(QStringLiteral("region graph") + suffix, std::move(edges));
    viewer.setPoints(QStringLiteral("region nodes") + suffix, std::move(nodes));
  }
}

void updatePairLayers(MeshViewer& viewer, const SceneInputs& in, const core::Mesh& b) {
  const QMatrix4x4 ta = sideTransform(in, 0), tb = sidePlacement(b, 1);
  const auto& a = in.models[0]->mesh;
  PointData ends;
  ends.size = 9.0f;
  ends.onTop = true;
  LineData lines;
  lines.width = 1.5f;
  lines.onTop = true;
  PointData selected;
  selected.size = 16.0f;
  selected.onTop = true;
  if (in.pairs) {
    for (std::size_t i = 0; i < in.pairs->pairs.size(); ++i) {
      const auto& p = in.pairs->pairs[i];
      if (p.a < 0 || p.a >= a.vertexCount() || p.b < 0 || p.b >= b.vertexCount()) continue;
      const bool isSelected = static_cast<int>(i) == in.selectedPair;
      const QColor c = pairColor(p.origin == core::PairOrigin::Manual, p.enabled, isSelected);
      const QVector3D pa = ta.map(vertexAt(a, p.a)), pb = tb.map(vertexAt(b, p.b));
      PointData& target = isSelected ? selected : ends;
      push(target.positions, pa);
      push(target.positions, pb);
      push(target.colors, c);
      push(target.colors, c);
      push(lines.positions, pa);
      push(lines.positions, pb);
      push(lines.colors, c);
      push(lines.colors, c);
    }
  }
  viewer.setLines(QStringLiteral("pair lines"), std::move(lines));
  viewer.setPoints(QStringLiteral("pair ends"), std::move(ends));
  if (!selected.positions.empty())
    viewer.setPoints(QStringLiteral("selected pair"), std::move(selected));
  else
    viewer.removeLayer(QStringLiteral("selected pair"));
}

void addFeatures(MeshViewer& viewer, const SceneInputs& in) {
  const core::Mesh b = shownMesh(in, 1);
  addModel(viewer, *in.models[0], 0, sideTransform(in, 0));
  SurfaceData s = surfaceFromMesh(b, modelColor(1));
  s.transform = sidePlacement(b, 1);
  viewer.setSurface(modelLayerName(1), std::move(s));
  updatePairLayers(viewer, in, b);
}

} // namespace

QString modelLayerName(int slot) { return slot == 0 ? QStringLiteral("model A") : QStringLiteral("model B"); }

void updatePairLayers(MeshViewer& viewer, const SceneInputs& in) {
  if (!in.models[0] || !in.models[1]) return;
  updatePairLayers(viewer, in, shownMesh(in, 1));
}

QColor pairColor(bool manual, bool enabled, bool selected) {
  if (selected) return QColor(255, 255, 255);
  if (!enabled) return QColor(120, 120, 120);
  return manual ? QColor(40, 230, 230) : QColor(250, 210, 40);
}

bool viewAvailable(View view, const SceneInputs& in) {
  switch (view) {
  case View::ModelA: return in.models[0] != nullptr;
  case View::ModelB: return in.models[1] != nullptr;
  case View::SideBySide: return in.models[0] || in.models[1];
  case View::SphereA: return sphereMatches(in, 0);
  case View::SphereB: return sphereMatches(in, 1);
  case View::SphereOverlay: return sphereMatches(in, 0) && sphereMatches(in, 1);
  case View::HullDistance:
  case View::Regions: return analysisMatches(in);
  case View::Features: return analysisMatches(in) && in.pairs != nullptr;
  case View::Morph: return in.morph && in.morph->gpu;
  }
  return false;
}

bool buildScene(MeshViewer& viewer, View view, const SceneInputs& in) {
  viewer.clearLayers();
  if (!viewAvailable(view, in)) return false;
  switch (view) {
  case View::ModelA: addModel(viewer, *in.models[0], 0, QMatrix4x4()); break;
  case View::ModelB: addModel(viewer, *in.models[1], 1, QMatrix4x4()); break;
  case View::SideBySide:
    for (int slot = 0; slot < 2; ++slot)
      if (in.models[slot]) addModel(viewer, *in.models[slot], slot, sideTransform(in, slot));
    break;
  case View::SphereA: addSphere(viewer, in, 0, QMatrix4x4()); break;
  case View::SphereB: addSphere(viewer, in, 1, QMatrix4x4()); break;
  case View::SphereOverlay: {
    // A's map as a light surface, A's edges (orange) and B's edges (blue) just above it. B's map
    // is the one the merge used: the feature-constrained one when it exists.
    const bool useFeature = in.featureMap && in.featureMap->status == core::Status::Ok &&
                            in.featureMap->sphereB.rows() == in.models[1]->mesh.vertexCount() &&
                            in.featureMap->sphereA.rows() == in.models[0]->mesh.vertexCount() && in.morph &&
                            in.morph->featureMapUsed;
    const core::MatX3d& sa = useFeature ? in.featureMap->sphereA : in.spheres[0]->map.sphere;
    const core::MatX3d& sb = useFeature ? in.featureMap->sphereB : in.spheres[1]->map.sphere;
    core::Mesh sphereA;
    sphereA.V = sa;
    sphereA.F = in.models[0]->mesh.F;
    SurfaceData s = surfaceFromMesh(sphereA, QColor(235, 235, 235));
    s.normals.assign(s.positions.begin(), s.positions.end());
    viewer.setSurface(QStringLiteral("sphere A"), std::move(s));
    viewer.setLines(QStringLiteral("edges A"), edgeLines(sa, in.models[0]->mesh.F, QColor(210, 110, 30), 1.002f));
    viewer.setLines(QStringLiteral("edges B"), edgeLines(sb, in.models[1]->mesh.F, QColor(30, 80, 200), 1.004f));
    break;
  }
  case View::HullDistance: {
    const auto& ca = in.correspondence->analysisA.concavity;
    const auto& cb = in.correspondence->analysisB.concavity;
    // The colour range ends at the 98th percentile of both models, so one deep pocket does not
    // turn everything else dark; deeper points show the top colour.
    std::vector<double> all(ca.normalised.data(), ca.normalised.data() + ca.normalised.size());
    all.insert(all.end(), cb.normalised.data(), cb.normalised.data() + cb.normalised.size());
    std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(0.98 * static_cast<double>(all.size() - 1)), all.end());
    const double hi = std::max(all[static_cast<std::size_t>(0.98 * static_cast<double>(all.size() - 1))], 1e-12);
    for (int slot = 0; slot < 2; ++slot) {
      const core::Mesh shown = shownMesh(in, slot);
      SurfaceData s = surfaceWithVertexValues(shown, slot == 0 ? ca.normalised : cb.normalised, 0.0, hi, scalarColorMap());
      s.transform = sidePlacement(shown, slot);
      viewer.setSurface(modelLayerName(slot), std::move(s));
    }
    LegendData legend;
    legend.title = QCoreApplication::translate("SceneBuilder", "Distance to the convex hull / bounding-box diagonal");
    legend.minValue = 0.0;
    legend.maxValue = hi;
    legend.stops = scalarColorMap();
    viewer.setLegend(legend);
    break;
  }
  case View::Regions: addRegions(viewer, in); break;
  case View::Features: addFeatures(viewer, in); break;
  case View::Morph: viewer.setMorph(QStringLiteral("morph"), in.morph->gpu); break;
  }
  return true;
}

} // namespace spheremorph::ui
