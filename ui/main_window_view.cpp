// MainWindow's views: the View menu, switching views and rebuilding the scene from the results.
#include "ui/main_window.h"

#include "ui/mesh_viewer.h"
#include "ui/morph_bar.h"
#include "ui/pair_drag_tool.h"
#include "ui/pair_panel.h"
#include "ui/pipeline_controller.h"
#include "ui/scene_builder.h"

#include <QAction>
#include <QStatusBar>
#include <QActionGroup>
#include <QMenuBar>

#include <algorithm>

namespace spheremorph::ui {

void MainWindow::createViewMenu(QAction*& fit, QAction*& reset) {
  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
  viewGroup_ = new QActionGroup(this);
  int key = 1;
  for (View v : allViews()) {
    QAction* a = viewMenu->addAction(viewTitle(v));
    a->setCheckable(true);
    a->setObjectName(QStringLiteral("view-") + viewKey(v));
    if (key <= 9) a->setShortcut(QKeySequence(Qt::ALT | static_cast<Qt::Key>(Qt::Key_0 + key)));
    ++key;
    viewGroup_->addAction(a);
    viewActions_[v] = a;
    connect(a, &QAction::triggered, this, [this, v] { setView(v); });
  }
  viewMenu->addSeparator();
  fit = viewMenu->addAction(tr("&Fit"), viewer_, &MeshViewer::fitView);
  fit->setShortcut(Qt::Key_F);
  fit->setObjectName(QStringLiteral("actionFit"));
  reset = viewMenu->addAction(tr("&Reset camera"), viewer_, &MeshViewer::resetView);
  reset->setShortcut(Qt::Key_R);
  reset->setObjectName(QStringLiteral("actionReset"));
  viewMenu->addSeparator();
  auto* back = viewMenu->addAction(tr("Morph: previous frame"), this, [this] { morphBar_->step(-1); });
  back->setShortcut(Qt::Key_Left);
  back->setObjectName(QStringLiteral("actionPrevFrame"));
  auto* forward = viewMenu->addAction(tr("Morph: next frame"), this, [this] { morphBar_->step(1); });
  forward->setShortcut(Qt::Key_Right);
  forward->setObjectName(QStringLiteral("actionNextFrame"));
}

void MainWindow::setView(View view) {
  userChoseView_ = true;
  applyView(view);
}

void MainWindow::applyView(View view) {
  viewChangedSinceBuild_ = viewChangedSinceBuild_ || view != view_;
  view_ = view;
  viewer_->setTool(view == View::Features ? pairTool_ : nullptr);
  if (auto it = viewActions_.find(view); it != viewActions_.end()) it->second->setChecked(true);
  rebuildScene();
}

SceneInputs MainWindow::sceneInputs() const {
  SceneInputs inputs;
  for (int s = 0; s < 2; ++s) {
    inputs.models[s] = controller_->model(s);
    inputs.spheres[s] = controller_->sphere(s);
  }
  inputs.correspondence = controller_->correspondence();
  inputs.pairs = previewPairs_ ? std::make_shared<const core::FeaturePairs>(*previewPairs_) : controller_->pairs();
  inputs.featureMap = controller_->featureMap();
  inputs.morph = controller_->morph();
  inputs.selectedPair = selectedPair_;
  return inputs;
}

void MainWindow::rebuildScene() {
  const bool had = !viewer_->layerNames().isEmpty();
  buildScene(*viewer_, view_, sceneInputs());
  // Keep the user's camera when a view is refreshed with new results; frame a new view.
  if (!had || viewChangedSinceBuild_) viewer_->fitView();
  viewChangedSinceBuild_ = false;
  // A reopened project's camera, once its view has something to show.
  if (pendingCamera_ && !pendingProject_ && !viewer_->layerNames().isEmpty() && viewKey(view_).toStdString() == projectView_) {
    pendingCamera_ = false;
    const auto& c = projectCamera_;
    viewer_->camera().setState(QVector3D(static_cast<float>(c.target[0]), static_cast<float>(c.target[1]), static_cast<float>(c.target[2])),
                               static_cast<float>(c.distance),
                               QQuaternion(static_cast<float>(c.rotation[0]), static_cast<float>(c.rotation[1]),
                                           static_cast<float>(c.rotation[2]), static_cast<float>(c.rotation[3])));
    viewer_->update();
  }
  emit sceneChanged();
}

void MainWindow::updateViewActions() {
  const SceneInputs inputs = sceneInputs();
  for (auto& [v, action] : viewActions_) action->setEnabled(viewAvailable(v, inputs));
}

void MainWindow::onResultsChanged(Stage stage) {
  updateViewActions();
  bool affects = false;
  switch (stage) {
  case Stage::SphereA: affects = view_ == View::SphereA || view_ == View::SphereOverlay; break;
  case Stage::SphereB: affects = view_ == View::SphereB || view_ == View::SphereOverlay; break;
  case Stage::Correspondence: affects = view_ == View::HullDistance || view_ == View::Regions || view_ == View::Features; break;
  case Stage::FeatureMap: affects = view_ == View::SphereOverlay; break;
  case Stage::Merge:
  case Stage::Morph: affects = view_ == View::Morph || view_ == View::SphereOverlay; break;
  default: break;  // jobs without a result of their own
  }
  if (stage == Stage::Morph && controller_->morph() && controller_->isCurrent(Stage::Morph)) {
    const core::MapDistortion& d = controller_->morph()->mapDistortion;
    const core::MergeResult& merge = controller_->morph()->merge;
    QString message = tr("Morph ready: %1 merged faces; map distortion %2 mean, %3 at the 95th percentile.")
                          .arg(merge.merged.faceCount())
                          .arg(d.mean, 0, 'f', 2)
                          .arg(d.p95, 0, 'f', 1);
    if (merge.compaction && !merge.compaction->compacted)
      message += QLatin1Char(' ') + tr("The compact mesh missed its bound; the exact overlay is shown.");
    double turnedArea = 0, turnedDeg = 0;
    for (const core::TurnedPatch& part : controller_->morph()->turnedParts)
      if (part.area >= core::kNotableTurnedArea) turnedArea += part.area, turnedDeg = std::max(turnedDeg, part.maxTurnDeg);
    if (turnedArea > 0)
      message += QLatin1Char(' ') + tr("%1 % of A turns over on the way (up to %2°): there the in-betweens face away "
                                       "from both ends.")
                                        .arg(100 * turnedArea, 0, 'f', 1)
                                        .arg(turnedDeg, 0, 'f', 0);
    if (controller_->morph()->byIndex)
      message += QLatin1Char(' ') + tr("A and B have the same faces: vertex i of A morphs into vertex i of B.");
    const auto correspondence = controller_->correspondence();
    if (correspondence && correspondence->alignment.chosenByGuide)
      message += QLatin1Char(' ') + tr("B's pose follows the pairs: the surfaces alone fit best with B turned %1°.")
                                        .arg(correspondence->alignment.guideTurnDeg, 0, 'f', 0);
    else if (correspondence && correspondence->alignment.ambiguous)
      message += QLatin1Char(' ') + tr("The alignment is uncertain: B turned %1° fits almost as well; if B looks turned "
                                       "round, add a few pairs.")
                                        .arg(correspondence->alignment.runnerUpTurnDeg, 0, 'f', 0);
    statusBar()->showMessage(message);
  }
  if (!userChoseView_ && stage == Stage::Morph && controller_->morph()) {
    applyView(View::Morph);
    return;
  }
  if (affects) rebuildScene();
}

void MainWindow::setSelectedPair(int index) {
  selectedPair_ = index;
  pairPanel_->selectRow(index);
  if (view_ == View::Features) updatePairLayers(*viewer_, sceneInputs());
}

} // namespace spheremorph::ui
