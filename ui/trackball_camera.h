#pragma once
// A trackball (arcball) camera: rotate about a target, pan in the view plane, zoom by distance.
#include <QMatrix4x4>
#include <QPointF>
#include <QQuaternion>
#include <QSize>
#include <QVector3D>

namespace spheremorph::ui {

// Orbit camera around a target point; screen coordinates are widget pixels (origin top-left).
class TrackballCamera {
public:
  // Frames a bounding sphere (centre, radius) from the default direction (looking down -z).
  void reset(const QVector3D& center, float radius);
  // Frames a bounding sphere keeping the current orientation.
  void fit(const QVector3D& center, float radius);
  // Frames an axis-aligned box tightly for a viewport of `aspect` (width / height), keeping the
  // orientation: the closest distance at which all eight corners are inside the view.
  void fitBox(const QVector3D& lo, const QVector3D& hi, float aspect);

  // Starts a rotation drag at `pos` in a viewport of `size`.
  void beginRotate(QPointF pos, QSize size);
  // Continues the rotation drag (Shoemake's arcball: the rotation taking the start to the current
  // point on a virtual sphere over the viewport).
  void rotateTo(QPointF pos, QSize size);
  // Starts a pan drag at `pos`.
  void beginPan(QPointF pos);
  // Continues the pan drag: the target moves so the scene follows the cursor.
  void panTo(QPointF pos, QSize size);
  // Zooms by `steps` wheel notches (positive: closer).
  void zoom(float steps);
  // Rotates by a fixed quaternion (keyboard, tests).
  void rotateBy(const QQuaternion& q);

  // World-to-view transform.
  [[nodiscard]] QMatrix4x4 viewMatrix() const;
  // Perspective projection for a viewport aspect ratio.
  [[nodiscard]] QMatrix4x4 projectionMatrix(float aspect) const;
  // Camera position in world coordinates.
  [[nodiscard]] QVector3D eye() const;
  [[nodiscard]] QVector3D target() const { return target_; }
  [[nodiscard]] float distance() const { return distance_; }
  [[nodiscard]] QQuaternion rotation() const { return rotation_; }
  // Restores a saved state (project files).
  void setState(const QVector3D& target, float distance, const QQuaternion& rotation);
  [[nodiscard]] float verticalFovDegrees() const { return fovDeg_; }

private:
  [[nodiscard]] static QVector3D arcballPoint(QPointF pos, QSize size);

  QVector3D target_{0, 0, 0};
  float distance_ = 3.0f;
  float radius_ = 1.0f;
  float fovDeg_ = 35.0f;
  QQuaternion rotation_;  // world-to-camera rotation
  QQuaternion dragStartRotation_;
  QVector3D dragStartPoint_;
  QPointF panLast_;
};

} // namespace spheremorph::ui
