// MainWindow's feature-pair editing: the table dock, dragging and Shift-clicking in the feature
// view, import and export; every change is one undoable PairsEditCommand.
#include "core/features/feature_pairs.h"
#include "ui/main_window.h"
#include "ui/mesh_viewer.h"
#include "ui/pair_drag_tool.h"
#include "ui/pair_panel.h"
#include "ui/pair_table_model.h"
#include "ui/pairs_edit_command.h"
#include "ui/pipeline_controller.h"

#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QStatusBar>
#include <QUndoStack>

namespace spheremorph::ui {

void MainWindow::createPairDock() {
  undo_ = new QUndoStack(this);
  pairModel_ = new PairTableModel(this);
  pairPanel_ = new PairPanel(pairModel_, this);
  pairTool_ = new PairDragTool(viewer_, this);
  auto* dock = new QDockWidget(tr("Feature pairs"), this);
  dock->setObjectName(QStringLiteral("pairsDock"));
  dock->setWidget(pairPanel_);
  addDockWidget(Qt::RightDockWidgetArea, dock);

  connect(pairModel_, &PairTableModel::editRequested, this, &MainWindow::editPairs);
  connect(pairPanel_, &PairPanel::rowSelected, this, &MainWindow::setSelectedPair);
  connect(pairPanel_, &PairPanel::addRequested, this, &MainWindow::addPair);
  connect(pairPanel_, &PairPanel::deleteRequested, this, &MainWindow::deletePairs);
  connect(pairPanel_, &PairPanel::importRequested, this, &MainWindow::importPairs);
  connect(pairPanel_, &PairPanel::exportRequested, this, &MainWindow::exportPairs);

  connect(pairTool_, &PairDragTool::pairGrabbed, this, &MainWindow::setSelectedPair);
  connect(pairTool_, &PairDragTool::endMoved, this, &MainWindow::onPairEndMoved);
  connect(pairTool_, &PairDragTool::endDropped, this, [this](int pair, int side, int vertex) {
    onPairEndMoved(pair, side, vertex);
    const core::FeaturePairs moved = *previewPairs_;
    previewPairs_.reset();
    editPairs(moved, tr("Move pair %1").arg(pair + 1));
  });
  connect(pairTool_, &PairDragTool::dragAbandoned, this, [this](int) {
    previewPairs_.reset();
    refreshPairs();
  });
  connect(pairTool_, &PairDragTool::pairStarted, this, [this](int a) {
    statusBar()->showMessage(tr("Pair started at vertex %1 of A: Shift-click model B to finish it.").arg(a), 10000);
  });
  connect(pairTool_, &PairDragTool::pairAdded, this, [this](int a, int b) {
    core::FeaturePairs next = currentPairs();
    next.pairs.push_back({a, b, core::PairOrigin::Manual, true, {}});
    selectedPair_ = static_cast<int>(next.pairs.size()) - 1;
    editPairs(next, tr("Add pair %1").arg(next.pairs.size()));
  });
}

core::FeaturePairs MainWindow::currentPairs() const {
  const auto pairs = controller_->pairs();
  return pairs ? *pairs : core::FeaturePairs{};
}

void MainWindow::editPairs(const core::FeaturePairs& pairs, const QString& description) {
  if (!controller_->model(0) || !controller_->model(1) || pairs == currentPairs()) return;
  undo_->push(new PairsEditCommand(controller_, currentPairs(), pairs, description));
}

void MainWindow::refreshPairs() {
  const auto a = controller_->model(0), b = controller_->model(1);
  const core::FeaturePairs pairs = previewPairs_ ? *previewPairs_ : currentPairs();
  std::vector<double> errors;
  const auto sa = controller_->sphere(0), sb = controller_->sphere(1);
  const auto fm = controller_->featureMap();
  // B's map as the merge will use it: the feature-constrained one when it is current.
  const bool inter = controller_->isCurrent(Stage::FeatureMap) && fm && fm->status == core::Status::Ok;
  const core::MatX3d* mapA = inter ? &fm->sphereA : (sa ? &sa->map.sphere : nullptr);
  const core::MatX3d* mapB = inter ? &fm->sphereB : (sb ? &sb->map.sphere : nullptr);
  if (a && b && mapA && mapB && mapA->rows() == a->mesh.vertexCount() && mapB->rows() == b->mesh.vertexCount())
    errors = pairErrorsDeg(pairs, *mapA, *mapB);
  pairModel_->setPairs(pairs, std::move(errors), a ? a->mesh.vertexCount() : 0, b ? b->mesh.vertexCount() : 0);
  pairTool_->setPairs(pairs);
  pairPanel_->setEditable(a && b && morphable(a->report) && morphable(b->report));
  pairPanel_->selectRow(selectedPair_);
}

void MainWindow::onPairEndMoved(int pair, int side, int vertex) {
  if (!previewPairs_) previewPairs_ = currentPairs();
  if (pair < 0 || pair >= static_cast<int>(previewPairs_->pairs.size())) return;
  auto& p = previewPairs_->pairs[static_cast<std::size_t>(pair)];
  (side == 0 ? p.a : p.b) = vertex;
  p.origin = core::PairOrigin::Manual;
  selectedPair_ = pair;
  refreshPairs();
  updatePairLayers(*viewer_, sceneInputs());
}

void MainWindow::addPair() {
  core::FeaturePairs next = currentPairs();
  const int row = pairPanel_->selectedRow();
  core::FeaturePair p{0, 0, core::PairOrigin::Manual, true, {}};
  if (row >= 0 && row < static_cast<int>(next.pairs.size())) {
    p.a = next.pairs[static_cast<std::size_t>(row)].a;
    p.b = next.pairs[static_cast<std::size_t>(row)].b;
  }
  next.pairs.push_back(p);
  selectedPair_ = static_cast<int>(next.pairs.size()) - 1;
  editPairs(next, tr("Add pair %1").arg(next.pairs.size()));
}

void MainWindow::deletePairs(const QList<int>& rows) {
  core::FeaturePairs next = currentPairs();
  for (auto it = rows.rbegin(); it != rows.rend(); ++it)
    if (*it >= 0 && *it < static_cast<int>(next.pairs.size())) next.pairs.erase(next.pairs.begin() + *it);
  selectedPair_ = -1;
  editPairs(next, rows.size() == 1 ? tr("Delete pair %1").arg(rows.front() + 1) : tr("Delete %1 pairs").arg(rows.size()));
}

void MainWindow::importPairs() {
  const QStringList files = QFileDialog::getOpenFileNames(
      this, tr("Import pairs: one CSV file, or the landmark files of A and B (in that order)"), QString(),
      tr("Pairs and landmarks (*.csv *.pp *.txt *.lmk);;All files (*)"));
  if (!files.isEmpty()) importPairsFrom(files);
}

bool MainWindow::importPairsFrom(const QStringList& files) {
  const auto a = controller_->model(0), b = controller_->model(1);
  if (!a || !b) return false;
  try {
    core::FeaturePairs imported;
    if (files.size() == 1)
      imported = core::readPairsCsv(files[0].toStdString(), a->mesh.vertexCount(), b->mesh.vertexCount());
    else if (files.size() == 2)
      imported = core::importLandmarks(files[0].toStdString(), a->mesh, files[1].toStdString(), b->mesh);
    else
      throw core::Error(core::Status::BadInput, tr("choose one CSV file or two landmark files").toStdString());
    editPairs(imported, tr("Import %n pair(s)", nullptr, static_cast<int>(imported.pairs.size())));
    return true;
  } catch (const core::Error& e) {
    showError(tr("Import pairs"), QString::fromStdString(e.what()));
    statusBar()->showMessage(QString::fromStdString(e.what()), 15000);
    return false;
  }
}

void MainWindow::exportPairs() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export pairs"), QStringLiteral("pairs.csv"), tr("CSV files (*.csv)"));
  if (!path.isEmpty()) exportPairsTo(path);
}

bool MainWindow::exportPairsTo(const QString& path) {
  try {
    core::writePairsCsv(currentPairs(), path.toStdString());
    statusBar()->showMessage(tr("Wrote %1.").arg(QFileInfo(path).fileName()), 5000);
    return true;
  } catch (const core::Error& e) {
    showError(tr("Export pairs"), QString::fromStdString(e.what()));
    return false;
  }
}

} // namespace spheremorph::ui
