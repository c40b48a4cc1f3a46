#pragma once
// The export dialog: where to, how many frames, and which of PNG images, mesh frames (OBJ/PLY)
// and the glTF morph file.
#include "ui/frame_exporter.h"

#include <QDialog>

class QLineEdit;
class QSpinBox;
class QCheckBox;
class QComboBox;

namespace spheremorph::ui {

// Asks for an ExportRequest.
class ExportDialog : public QDialog {
  Q_OBJECT
public:
  ExportDialog(const ExportRequest& initial, QWidget* parent = nullptr);
  [[nodiscard]] ExportRequest request() const;

private:
  QLineEdit* folder_;
  QSpinBox* frames_;
  QCheckBox* png_;
  QSpinBox *width_, *height_;
  QComboBox* meshes_;
  QCheckBox* gltf_;
};

} // namespace spheremorph::ui
