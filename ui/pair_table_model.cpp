#include "ui/pair_table_model.h"

#include "core/features/feature_map.h"

#include <QColor>
#include <cmath>
#include <limits>

namespace spheremorph::ui {

PairTableModel::PairTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void PairTableModel::setPairs(const core::FeaturePairs& pairs, std::vector<double> errorsDeg, int vertexCountA, int vertexCountB) {
  beginResetModel();
  pairs_ = pairs;
  errors_ = std::move(errorsDeg);
  errors_.resize(pairs_.pairs.size(), std::numeric_limits<double>::quiet_NaN());
  countA_ = vertexCountA;
  countB_ = vertexCountB;
  endResetModel();
}

double PairTableModel::errorDeg(int row) const {
  return row >= 0 && row < static_cast<int>(errors_.size()) ? errors_[static_cast<std::size_t>(row)]
                                                            : std::numeric_limits<double>::quiet_NaN();
}

int PairTableModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : static_cast<int>(pairs_.pairs.size()); }

int PairTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant PairTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const auto& p = pairs_.pairs[static_cast<std::size_t>(index.row())];
  const bool manual = p.origin == core::PairOrigin::Manual;
  switch (index.column()) {
  case ColumnA:
    if (role == Qt::DisplayRole || role == Qt::EditRole) return p.a;
    if (role == Qt::ToolTipRole && !p.name.empty()) return QString::fromStdString(p.name);
    break;
  case ColumnB:
    if (role == Qt::DisplayRole || role == Qt::EditRole) return p.b;
    break;
  case ColumnOrigin:
    if (role == Qt::DisplayRole) return manual ? tr("manual") : tr("auto");
    if (role == Qt::ForegroundRole) return manual ? QColor(20, 140, 140) : QColor(150, 110, 0);
    break;
  case ColumnEnabled:
    if (role == Qt::CheckStateRole) return p.enabled ? Qt::Checked : Qt::Unchecked;
    break;
  case ColumnError: {
    const double e = errorDeg(index.row());
    if (role == Qt::DisplayRole) return std::isnan(e) ? QStringLiteral("–") : QString::number(e, 'f', 2) + QStringLiteral("°");
    if (role == Qt::TextAlignmentRole) return static_cast<int>(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::UserRole) return e;
    break;
  }
  default: break;
  }
  return {};
}

QVariant PairTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Vertical) return section + 1;
  switch (section) {
  case ColumnA: return tr("A vertex");
  case ColumnB: return tr("B vertex");
  case ColumnOrigin: return tr("Origin");
  case ColumnEnabled: return tr("On");
  case ColumnError: return tr("Error");
  default: return {};
  }
}

Qt::ItemFlags PairTableModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  Qt::ItemFlags f = Qt::ItemIsSelectable | Qt::ItemIsEnabled;
  if (index.column() == ColumnA || index.column() == ColumnB) f |= Qt::ItemIsEditable;
  if (index.column() == ColumnEnabled) f |= Qt::ItemIsUserCheckable;
  return f;
}

bool PairTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (!index.isValid() || index.row() >= rowCount()) return false;
  core::FeaturePairs next = pairs_;
  auto& p = next.pairs[static_cast<std::size_t>(index.row())];
  const int row = index.row() + 1;
  if (index.column() == ColumnEnabled && role == Qt::CheckStateRole) {
    p.enabled = value.toInt() == Qt::Checked;
    emit editRequested(next, p.enabled ? tr("Enable pair %1").arg(row) : tr("Disable pair %1").arg(row));
    return true;
  }
  if ((index.column() == ColumnA || index.column() == ColumnB) && role == Qt::EditRole) {
    bool ok = false;
    const int v = value.toInt(&ok);
    const int count = index.column() == ColumnA ? countA_ : countB_;
    if (!ok || v < 0 || v >= count) return false;
    int& target = index.column() == ColumnA ? p.a : p.b;
    if (target == v) return false;
    target = v;
    p.origin = core::PairOrigin::Manual;  // the user decided it
    emit editRequested(next, tr("Edit pair %1").arg(row));
    return true;
  }
  return false;
}

std::vector<double> pairErrorsDeg(const core::FeaturePairs& pairs, const core::MatX3d& sphereA, const core::MatX3d& sphereB) {
  std::vector<double> out;
  out.reserve(pairs.pairs.size());
  for (const auto& p : pairs.pairs) {
    const bool valid = p.a >= 0 && p.a < sphereA.rows() && p.b >= 0 && p.b < sphereB.rows();
    out.push_back(valid ? core::angleDeg(sphereA.row(p.a).transpose(), sphereB.row(p.b).transpose())
                        : std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

} // namespace spheremorph::ui
