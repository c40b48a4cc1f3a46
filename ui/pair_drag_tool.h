#pragma once
// Editing feature pairs with the mouse in the side-by-side feature view: press on a pair's end
// and drag it over its model (the end follows the vertex under the cursor, found by ray
// picking); Shift-click on A, then on B, adds a pair. The tool only reports; the window edits.
#include "core/features/feature_pairs.h"
#include "ui/mesh_viewer.h"
#include "ui/scene_builder.h"

#include <QObject>

namespace spheremorph::ui {

// A ViewerTool for the feature view's layers "model A" and "model B".
class PairDragTool : public QObject, public ViewerTool {
  Q_OBJECT
public:
  explicit PairDragTool(MeshViewer* viewer, QObject* parent = nullptr);
  // The pairs whose ends can be grabbed (those the view shows).
  void setPairs(const core::FeaturePairs& pairs) { pairs_ = pairs; }
  // Pixels within which a press grabs a pair's end.
  static constexpr double kGrabRadius = 12.0;

  bool mousePress(QMouseEvent* event) override;
  bool mouseMove(QMouseEvent* event) override;
  bool mouseRelease(QMouseEvent* event) override;
  // Widget position of pair `pair`'s end on `side` (0 = A, 1 = B), if it is shown.
  [[nodiscard]] std::optional<QPointF> endPosition(int pair, int side) const;

signals:
  // A press grabbed pair `pair`.
  void pairGrabbed(int pair);
  // While dragging: the end on `side` is now over `vertex` (a preview; nothing is committed).
  void endMoved(int pair, int side, int vertex);
  // The drag ended with the end on `side` at `vertex` (differs from where it started).
  void endDropped(int pair, int side, int vertex);
  // The drag ended where it started (or off the model): drop the preview.
  void dragAbandoned(int pair);
  // Shift-clicked A at `vertexA`; the next Shift-click on B completes the pair.
  void pairStarted(int vertexA);
  // Shift-clicks on A then B asked for the pair (vertexA, vertexB).
  void pairAdded(int vertexA, int vertexB);

private:
  MeshViewer* viewer_;
  core::FeaturePairs pairs_;
  int dragPair_ = -1, dragSide_ = 0, startVertex_ = -1, currentVertex_ = -1;
  int pendingA_ = -1;
};

} // namespace spheremorph::ui
