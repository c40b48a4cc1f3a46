#pragma once
// The feature-pair dock: the editable pair table and its buttons (add, delete, import, export).
// It only asks; the window turns each request into an undoable edit for the controller.
#include <QWidget>

class QTableView;
class QPushButton;
class QLabel;

namespace spheremorph::ui {

class PairTableModel;

// Shows a PairTableModel and forwards the user's requests.
class PairPanel : public QWidget {
  Q_OBJECT
public:
  explicit PairPanel(PairTableModel* model, QWidget* parent = nullptr);
  [[nodiscard]] QTableView* table() const { return table_; }
  // Selects (and scrolls to) pair `row`; -1 clears the selection. Emits nothing.
  void selectRow(int row);
  // The first selected row, or -1.
  [[nodiscard]] int selectedRow() const;
  // Enables the editing buttons (pairs exist to edit).
  void setEditable(bool on);

signals:
  void rowSelected(int row);
  void addRequested();
  void deleteRequested(const QList<int>& rows);
  void importRequested();
  void exportRequested();

private:
  QTableView* table_;
  QPushButton *add_, *delete_, *import_, *export_;
  QLabel* hint_;
  bool quietSelection_ = false;
};

} // namespace spheremorph::ui
