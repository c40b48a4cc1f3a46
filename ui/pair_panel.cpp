#include "ui/pair_panel.h"

#include "ui/pair_table_model.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

namespace spheremorph::ui {

PairPanel::PairPanel(PairTableModel* model, QWidget* parent) : QWidget(parent) {
  table_ = new QTableView(this);
  table_->setObjectName(QStringLiteral("pairTable"));
  table_->setModel(model);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed | QAbstractItemView::AnyKeyPressed);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->setDefaultSectionSize(22);
  add_ = new QPushButton(tr("Add"), this);
  add_->setObjectName(QStringLiteral("addPair"));
  add_->setToolTip(tr("Add a manual pair (or Shift-click model A, then model B, in the feature view)"));
  delete_ = new QPushButton(tr("Delete"), this);
  delete_->setObjectName(QStringLiteral("deletePair"));
  import_ = new QPushButton(tr("Import…"), this);
  import_->setToolTip(tr("Read pairs from CSV, or landmarks of A and B (MeshLab .pp or index lists)"));
  export_ = new QPushButton(tr("Export…"), this);
  export_->setToolTip(tr("Write the pairs as CSV"));
  hint_ = new QLabel(this);
  hint_->setWordWrap(true);
  hint_->setText(tr("Drag a pair's end over the model in the feature view; Shift-click A then B to add one."));

  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {add_, delete_, import_, export_}) buttons->addWidget(b);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(table_);
  layout->addLayout(buttons);
  layout->addWidget(hint_);

  connect(add_, &QPushButton::clicked, this, &PairPanel::addRequested);
  connect(import_, &QPushButton::clicked, this, &PairPanel::importRequested);
  connect(export_, &QPushButton::clicked, this, &PairPanel::exportRequested);
  connect(delete_, &QPushButton::clicked, this, [this] {
    QList<int> rows;
    for (const QModelIndex& i : table_->selectionModel()->selectedRows()) rows << i.row();
    std::sort(rows.begin(), rows.end());
    if (!rows.isEmpty()) emit deleteRequested(rows);
  });
  connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
    if (!quietSelection_) emit rowSelected(selectedRow());
  });
  setEditable(false);
}

void PairPanel::selectRow(int row) {
  quietSelection_ = true;
  if (row < 0 || row >= table_->model()->rowCount()) {
    table_->clearSelection();
  } else {
    table_->selectRow(row);
    table_->scrollTo(table_->model()->index(row, 0));
  }
  quietSelection_ = false;
}

int PairPanel::selectedRow() const {
  const auto rows = table_->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.front().row();
}

void PairPanel::setEditable(bool on) {
  for (QPushButton* b : {add_, delete_, import_, export_}) b->setEnabled(on);
}

} // namespace spheremorph::ui
