#include "ui/pair_drag_tool.h"

#include <QMouseEvent>
#include <cmath>

namespace spheremorph::ui {

PairDragTool::PairDragTool(MeshViewer* viewer, QObject* parent) : QObject(parent), viewer_(viewer) {}

std::optional<QPointF> PairDragTool::endPosition(int pair, int side) const {
  if (pair < 0 || pair >= static_cast<int>(pairs_.pairs.size())) return std::nullopt;
  const auto& p = pairs_.pairs[static_cast<std::size_t>(pair)];
  const auto world = viewer_->surfaceVertex(modelLayerName(side), side == 0 ? p.a : p.b);
  if (!world) return std::nullopt;
  return viewer_->projectToWidget(*world);
}

bool PairDragTool::mousePress(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return false;
  const QPointF pos = event->position();
  if (event->modifiers() & Qt::ShiftModifier) {
    if (const auto hitA = viewer_->pickSurface(modelLayerName(0), pos)) {
      pendingA_ = hitA->vertex;
      emit pairStarted(pendingA_);
      return true;
    }
    if (const auto hitB = viewer_->pickSurface(modelLayerName(1), pos); hitB && pendingA_ >= 0) {
      emit pairAdded(pendingA_, hitB->vertex);
      pendingA_ = -1;
      return true;
    }
    return false;
  }
  if (event->modifiers() != Qt::NoModifier) return false;
  // The nearest pair end within the grab radius.
  double best = kGrabRadius;
  dragPair_ = -1;
  for (int i = 0; i < static_cast<int>(pairs_.pairs.size()); ++i)
    for (int side = 0; side < 2; ++side)
      if (const auto at = endPosition(i, side)) {
        const double d = std::hypot(at->x() - pos.x(), at->y() - pos.y());
        if (d <= best) {
          best = d;
          dragPair_ = i;
          dragSide_ = side;
        }
      }
  if (dragPair_ < 0) return false;
  const auto& p = pairs_.pairs[static_cast<std::size_t>(dragPair_)];
  startVertex_ = currentVertex_ = dragSide_ == 0 ? p.a : p.b;
  emit pairGrabbed(dragPair_);
  return true;
}

bool PairDragTool::mouseMove(QMouseEvent* event) {
  if (dragPair_ < 0) return false;
  if (const auto hit = viewer_->pickSurface(modelLayerName(dragSide_), event->position()); hit && hit->vertex != currentVertex_) {
    currentVertex_ = hit->vertex;
    emit endMoved(dragPair_, dragSide_, currentVertex_);
  }
  return true;
}

bool PairDragTool::mouseRelease(QMouseEvent*) {
  if (dragPair_ < 0) return false;
  const int pair = dragPair_;
  dragPair_ = -1;
  if (currentVertex_ != startVertex_)
    emit endDropped(pair, dragSide_, currentVertex_);
  else
    emit dragAbandoned(pair);
  return true;
}

} // namespace spheremorph::ui
