#include "ui/main_window.h"

#include "core/io/load_mesh.h"
#include "ui/mesh_viewer.h"
#include "ui/model_panel.h"
#include "ui/morph_bar.h"
#include "ui/options_panel.h"
#include "ui/pair_drag_tool.h"
#include "ui/pair_panel.h"
#include "ui/pair_table_model.h"
#include "ui/pipeline_controller.h"
#include "ui/resources.h"
#include "ui/scene_builder.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QIcon>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

namespace spheremorph::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  initResources();
  setWindowIcon(QIcon(QStringLiteral(":/icons/spheremorph.png")));
  setWindowTitle(tr("Spheremorph"));
  setAcceptDrops(true);
  controller_ = new PipelineController(this);
  viewer_ = new MeshViewer(this);
  viewer_->setObjectName(QStringLiteral("viewer"));
  setCentralWidget(viewer_);
  createDocks();
  createMorphBar();
  createOptionsDock();
  createPairDock();
  createActions();
  createStatusBar();

  connect(controller_, &PipelineController::modelChanged, this, &MainWindow::onModelChanged);
  connect(controller_, &PipelineController::resultsChanged, this, &MainWindow::onResultsChanged);
  connect(controller_, &PipelineController::stageFailed, this, &MainWindow::onStageFailed);
  connect(controller_, &PipelineController::resultsChanged, this, [this](Stage) { refreshPairs(); });
  connect(controller_, &PipelineController::modelFailed, this, [this](int slot, const QString& message) {
    panels_[slot & 1]->setError(message);
    pendingLoad_[slot & 1].clear();
  });
  connect(controller_, &PipelineController::stageCancelled, this,
          [this](const QString& stage) { statusBar()->showMessage(tr("%1: cancelled; the previous result is kept").arg(stage), 8000); });
  connect(controller_, &PipelineController::stageStarted, this, [this](const QString& stage) {
    stageLabel_->setText(stage);
    progress_->setValue(0);
  });
  // Every repaint of the window composes it again with the GL view, so the bar moves in whole
  // percent steps and at most five times a second.
  connect(controller_, &PipelineController::progressChanged, this, [this](double fraction, const QString&) {
    const int value = static_cast<int>(fraction * 100.0) * 10;
    if (value == progress_->value() || (progressClock_.isValid() && progressClock_.elapsed() < 200 && value < 1000)) return;
    progressClock_.start();
    progress_->setValue(value);
  });
  connect(controller_, &PipelineController::busyChanged, this, [this](bool busy) {
    progress_->setVisible(busy);
    cancelButton_->setVisible(busy);
    stageLabel_->setVisible(busy);
  });
  resize(1280, 820);
  updateViewActions();
}

MainWindow::~MainWindow() = default;

void MainWindow::createDocks() {
  auto* dock = new QDockWidget(tr("Models"), this);
  dock->setObjectName(QStringLiteral("modelsDock"));
  auto* content = new QWidget;
  auto* layout = new QVBoxLayout(content);
  layout->setContentsMargins(0, 0, 0, 0);
  for (int slot = 0; slot < 2; ++slot) {
    panels_[slot] = new ModelPanel(slot, content);
    panels_[slot]->setObjectName(slot == 0 ? QStringLiteral("panelA") : QStringLiteral("panelB"));
    layout->addWidget(panels_[slot]);
    connect(panels_[slot], &ModelPanel::openRequested, this, &MainWindow::chooseFile);
    connect(panels_[slot], &ModelPanel::repairRequested, this,
            [this](int s, const core::RepairOptions& options) { controller_->repairModel(s, options); });
  }
  layout->addStretch();
  auto* scroll = new QScrollArea;
  scroll->setWidget(content);
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(300);
  dock->setWidget(scroll);
  addDockWidget(Qt::LeftDockWidgetArea, dock);
}

void MainWindow::createMorphBar() {
  morphBar_ = new MorphBar(this);
  morphBar_->setObjectName(QStringLiteral("morphBar"));
  auto* bar = new QToolBar(tr("Morph"), this);
  bar->setObjectName(QStringLiteral("morphToolBar"));
  bar->addWidget(morphBar_);
  addToolBar(Qt::BottomToolBarArea, bar);
  // Scrubbing only changes the shader's uniform t: no geometry is uploaded.
  connect(morphBar_, &MorphBar::tChanged, this, [this](double t) { viewer_->setMorphT(static_cast<float>(t)); });
  connect(morphBar_, &MorphBar::checkerToggled, viewer_, &MeshViewer::setMorphChecker);
}

void MainWindow::createActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  auto* openA = file->addAction(tr("Open model &A…"), this, [this] { chooseFile(0); });
  openA->setObjectName(QStringLiteral("actionOpenA"));
  openA->setShortcut(QKeySequence::Open);
  auto* openB = file->addAction(tr("Open model &B…"), this, [this] { chooseFile(1); });
  openB->setObjectName(QStringLiteral("actionOpenB"));
  openB->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  recentMenu_ = file->addMenu(tr("Open &recent"));
  rebuildRecentMenu();
  file->addSeparator();
  auto* openProjectAction = file->addAction(tr("Open &project…"), this, &MainWindow::chooseProjectToOpen);
  openProjectAction->setObjectName(QStringLiteral("actionOpenProject"));
  auto* saveProjectAction = file->addAction(tr("Save pro&ject"), this, [this] { chooseProjectToSave(false); });
  saveProjectAction->setShortcut(QKeySequence::Save);
  saveProjectAction->setObjectName(QStringLiteral("actionSaveProject"));
  file->addAction(tr("Save project &as…"), this, [this] { chooseProjectToSave(true); })->setShortcut(QKeySequence::SaveAs);
  file->addSeparator();
  auto* exportAction = file->addAction(tr("&Export morph…"), this, &MainWindow::chooseExport);
  exportAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  exportAction->setObjectName(QStringLiteral("actionExport"));
  auto* shot = file->addAction(tr("Save &screenshot…"), this, &MainWindow::chooseScreenshotFile);
  shot->setObjectName(QStringLiteral("actionScreenshot"));
  file->addSeparator();
  auto* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undoAction = undo_->createUndoAction(this, tr("&Undo"));
  undoAction->setShortcut(QKeySequence::Undo);
  undoAction->setObjectName(QStringLiteral("actionUndo"));
  QAction* redoAction = undo_->createRedoAction(this, tr("&Redo"));
  redoAction->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence::Redo});
  redoAction->setObjectName(QStringLiteral("actionRedo"));
  edit->addAction(undoAction);
  edit->addAction(redoAction);

  QAction* fit = nullptr;
  QAction* reset = nullptr;
  createViewMenu(fit, reset);

  QMenu* pipeline = menuBar()->addMenu(tr("&Pipeline"));
  auto* resume = pipeline->addAction(tr("&Continue computing"), controller_, &PipelineController::resume);
  resume->setObjectName(QStringLiteral("actionResume"));
  auto* cancel = pipeline->addAction(tr("C&ancel"), this, &MainWindow::cancelWork);
  cancel->setShortcut(Qt::Key_Escape);

  QToolBar* tools = addToolBar(tr("Main"));
  tools->setObjectName(QStringLiteral("mainToolBar"));
  tools->addAction(openA);
  tools->addAction(openB);
  tools->addSeparator();
  for (View v : allViews()) tools->addAction(viewActions_[v]);
  tools->addSeparator();
  tools->addAction(fit);
  tools->addAction(reset);
  tools->addAction(shot);
  tools->addAction(exportAction);
}

void MainWindow::createStatusBar() {
  stageLabel_ = new QLabel;
  progress_ = new QProgressBar;
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(220);
  progress_->setTextVisible(false);
  cancelButton_ = new QToolButton;
  cancelButton_->setText(tr("Cancel"));
  cancelButton_->setObjectName(QStringLiteral("cancelButton"));
  connect(cancelButton_, &QToolButton::clicked, this, &MainWindow::cancelWork);
  statusBar()->addPermanentWidget(stageLabel_);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancelButton_);
  progress_->setVisible(false);
  cancelButton_->setVisible(false);
  stageLabel_->setVisible(false);
  statusBar()->showMessage(tr("Open two models (File → Open, or drop files on the window)."));
}

void MainWindow::cancelWork() {
  controller_->cancel();
  if (auto* exporter = findChild<FrameExporter*>(QStringLiteral("frameExporter"))) exporter->cancel();
}

void MainWindow::onModelChanged(int slot) {
  const auto model = controller_->model(slot);
  // Pair edits name vertices of the old model: they cannot be undone onto the new one.
  undo_->clear();
  previewPairs_.reset();
  selectedPair_ = -1;
  panels_[slot]->setModel(model);
  pendingLoad_[slot].clear();
  if (model) {
    const QString name = QFileInfo(model->path).fileName();
    statusBar()->showMessage(morphable(model->report) ? tr("%1 loaded.").arg(name)
                                                  : tr("%1 loaded, but it cannot be morphed yet: %2")
                                                        .arg(name, QString::fromStdString(core::morphabilityProblem(model->report))));
  }
  updateViewActions();
  View next = view_;
  if (!userChoseView_) {
    const bool both = controller_->model(0) && controller_->model(1);
    next = both ? View::SideBySide : (controller_->model(0) ? View::ModelA : View::ModelB);
  }
  viewChangedSinceBuild_ = true;  // a new model: frame it
  applyView(next);
  applyPendingProject();
  refreshPairs();
}

void MainWindow::onStageFailed(const QString& stage, const QString& message) {
  statusBar()->showMessage(tr("%1 failed: %2").arg(stage, message), 15000);
  showError(stage, message);
}

void MainWindow::showError(const QString& title, const QString& message) {
  if (quiet_) return;
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  controller_->cancel();
  QMainWindow::closeEvent(event);
}

} // namespace spheremorph::ui
