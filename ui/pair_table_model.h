#pragma once
// The feature-pair table: a QAbstractTableModel over core::FeaturePairs. It never changes the
// pairs itself: every edit is handed out as a new FeaturePairs value (editRequested), so the
// window can put it on the undo stack and give it to the controller, which reruns the stages
// that depend on the pairs and hands the new pairs back through setPairs().
#include "core/features/feature_pairs.h"

#include <QAbstractTableModel>
#include <vector>

namespace spheremorph::ui {

// Rows = pairs; columns: A vertex, B vertex, origin, enabled, angular error on the sphere.
class PairTableModel : public QAbstractTableModel {
  Q_OBJECT
public:
  enum Column { ColumnA, ColumnB, ColumnOrigin, ColumnEnabled, ColumnError, ColumnCount };

  explicit PairTableModel(QObject* parent = nullptr);

  // Shows `pairs` with one angular error (degrees, NaN when unknown) per pair, and the vertex
  // counts of A and B that edited indices are checked against.
  void setPairs(const core::FeaturePairs& pairs, std::vector<double> errorsDeg, int vertexCountA, int vertexCountB);
  [[nodiscard]] const core::FeaturePairs& pairs() const { return pairs_; }
  // Angular error of pair `row` in degrees (NaN when unknown).
  [[nodiscard]] double errorDeg(int row) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  // Vertex indices (checked against the model's vertex count) and the enabled box are editable;
  // an accepted edit emits editRequested and leaves this model unchanged until setPairs().
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;

signals:
  // The user asked for `pairs` instead of the present ones; `description` names the edit (undo menu).
  void editRequested(const core::FeaturePairs& pairs, const QString& description);

private:
  core::FeaturePairs pairs_;
  std::vector<double> errors_;
  int countA_ = 0, countB_ = 0;
};

// Angular distance in degrees between A's sphere point of each pair and B's (NaN for pairs whose
// vertices lie outside the maps). sphereA: #VA x 3, sphereB: #VB x 3.
std::vector<double> pairErrorsDeg(const core::FeaturePairs& pairs, const core::MatX3d& sphereA, const core::MatX3d& sphereB);

} // namespace spheremorph::ui
