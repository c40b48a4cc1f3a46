#pragma once
// Side-panel card for one model: file, validation report, what loading and repair did, and a
// Repair button when repair may make the model morphable (or a clear error when it cannot).
#include "core/mesh/repair.h"

#include <QWidget>
#include <memory>

class QLabel;
class QPushButton;
class QCheckBox;

namespace spheremorph::ui {

struct ModelState;

// Rich text summary of a model's validation report (also used in tooltips and tests).
QString reportHtml(const ModelState& state);

// Shows one model's state and offers repair.
class ModelPanel : public QWidget {
  Q_OBJECT
public:
  // `slot` 0 = A, 1 = B.
  explicit ModelPanel(int slot, QWidget* parent = nullptr);
  // Shows a loaded (or repaired) model.
  void setModel(const std::shared_ptr<const ModelState>& state);
  // Shows why loading failed.
  void setError(const QString& message);
  [[nodiscard]] QPushButton* repairButton() const { return repair_; }
  [[nodiscard]] QString reportText() const;

signals:
  // The user asked to repair this model with these options.
  void repairRequested(int slot, const core::RepairOptions& options);
  // The user asked to open a file into this slot.
  void openRequested(int slot);

private:
  int slot_;
  QLabel* title_;
  QLabel* report_;
  QPushButton* repair_;
  QCheckBox* largestOnly_;
};

} // namespace spheremorph::ui
