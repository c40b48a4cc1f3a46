#include "ui/export_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

namespace spheremorph::ui {

ExportDialog::ExportDialog(const ExportRequest& initial, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Export morph"));
  folder_ = new QLineEdit(initial.folder, this);
  auto* browse = new QPushButton(tr("Browse…"), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export to folder"), folder_->text());
    if (!dir.isEmpty()) folder_->setText(dir);
  });
  frames_ = new QSpinBox(this);
  folder_->setObjectName(QStringLiteral("exportFolder"));
  frames_->setObjectName(QStringLiteral("exportFrames"));
  frames_->setRange(2, 10000);
  frames_->setValue(initial.frames);
  png_ = new QCheckBox(tr("Rendered images (PNG)"), this);
  png_->setChecked(initial.png);
  width_ = new QSpinBox(this);
  height_ = new QSpinBox(this);
  for (QSpinBox* s : {width_, height_}) {
    s->setRange(16, 8192);
    s->setSuffix(tr(" px"));
  }
  width_->setValue(initial.size.width());
  height_->setValue(initial.size.height());
  meshes_ = new QComboBox(this);
  meshes_->addItem(tr("No mesh frames"));
  meshes_->addItem(tr("OBJ mesh frames"));
  meshes_->addItem(tr("PLY mesh frames"));
  meshes_->setCurrentIndex(!initial.meshes ? 0 : initial.meshFormat == core::FrameFormat::Obj ? 1 : 2);
  gltf_ = new QCheckBox(tr("glTF morph file (morph.glb)"), this);
  gltf_->setChecked(initial.gltf);
  png_->setObjectName(QStringLiteral("exportPng"));
  meshes_->setObjectName(QStringLiteral("exportMeshes"));
  gltf_->setObjectName(QStringLiteral("exportGltf"));

  auto* folderRow = new QHBoxLayout;
  folderRow->addWidget(folder_, 1);
  folderRow->addWidget(browse);
  auto* sizeRow = new QHBoxLayout;
  sizeRow->addWidget(width_);
  sizeRow->addWidget(height_);
  auto* form = new QFormLayout;
  form->addRow(tr("Folder"), folderRow);
  form->addRow(tr("Frames"), frames_);
  form->addRow(png_);
  form->addRow(tr("Image size"), sizeRow);
  form->addRow(tr("Meshes"), meshes_);
  form->addRow(gltf_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(buttons);
  connect(png_, &QCheckBox::toggled, width_, &QWidget::setEnabled);
  connect(png_, &QCheckBox::toggled, height_, &QWidget::setEnabled);
  width_->setEnabled(initial.png);
  height_->setEnabled(initial.png);
}

ExportRequest ExportDialog::request() const {
  ExportRequest r;
  r.folder = folder_->text();
  r.frames = frames_->value();
  r.png = png_->isChecked();
  r.size = QSize(width_->value(), height_->value());
  r.meshes = meshes_->currentIndex() > 0;
  r.meshFormat = meshes_->currentIndex() == 2 ? core::FrameFormat::Ply : core::FrameFormat::Obj;
  r.gltf = gltf_->isChecked();
  return r;
}

} // namespace spheremorph::ui
