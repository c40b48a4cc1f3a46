#include "ui/trackball_camera.h"

#include <algorithm>
#include <cmath>

namespace spheremorph::ui {

void TrackballCamera::reset(const QVector3D& center, float radius) {
  rotation_ = QQuaternion();
  fit(center, radius);
}

void TrackballCamera::fit(const QVector3D& center, float radius) {
  target_ = center;
  radius_ = radius > 0 ? radius : 1.0f;
  const float half = qDegreesToRadians(fovDeg_) * 0.5f;
  // Distance at which the sphere fits the vertical field of view, with a small margin.
  distance_ = 1.08f * radius_ / std::sin(half);
}

void TrackballCamera::fitBox(const QVector3D& lo, const QVector3D& hi, float aspect) {
  target_ = 0.5f * (lo + hi);
  radius_ = std::max(0.5f * (hi - lo).length(), 1e-6f);
  const float tanV = std::tan(qDegreesToRadians(fovDeg_) * 0.5f);
  const float tanH = tanV * (aspect > 0 ? aspect : 1.0f);
  float d = 0.0f;
  for (int i = 0; i < 8; ++i) {
    const QVector3D corner((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
    const QVector3D q = rotation_.rotatedVector(corner - target_);  // camera looks down -z
    d = std::max({d, q.z() + std::abs(q.x()) / tanH, q.z() + std::abs(q.y()) / tanV});
  }
  distance_ = 1.06f * std::max(d, 1e-6f);
}

QVector3D TrackballCamera::arcballPoint(QPointF pos, QSize size) {
  const float s = static_cast<float>(std::max(1, std::min(size.width(), size.height())));
  const float x = static_cast<float>(2.0 * pos.x() - size.width()) / s;
  const float y = static_cast<float>(size.height() - 2.0 * pos.y()) / s;
  const float r2 = x * x + y * y;
  if (r2 <= 1.0f) return {x, y, std::sqrt(1.0f - r2)};
  const float r = std::sqrt(r2);
  return {x / r, y / r, 0.0f};
}

void TrackballCamera::beginRotate(QPointF pos, QSize size) {
  dragStartRotation_ = rotation_;
  dragStartPoint_ = arcballPoint(pos, size);
}

void TrackballCamera::rotateTo(QPointF pos, QSize size) {
  const QVector3D p = arcballPoint(pos, size);
  const QQuaternion delta = QQuaternion::rotationTo(dragStartPoint_, p);
  // The drag is in camera space: pre-multiply onto the world-to-camera rotation.
  rotation_ = (delta * dragStartRotation_).normalized();
}

void TrackballCamera::beginPan(QPointF pos) { panLast_ = pos; }

void TrackballCamera::panTo(QPointF pos, QSize size) {
  const QPointF d = pos - panLast_;
  panLast_ = pos;
  // World units per pixel at the target's depth.
  const float perPixel = 2.0f * distance_ * std::tan(qDegreesToRadians(fovDeg_) * 0.5f) /
                         static_cast<float>(std::max(1, size.height()));
  const QQuaternion inv = rotation_.conjugated();
  const QVector3D right = inv.rotatedVector({1, 0, 0});
  const QVector3D up = inv.rotatedVector({0, 1, 0});
  target_ -= right * static_cast<float>(d.x()) * perPixel;
  target_ += up * static_cast<float>(d.y()) * perPixel;
}

void TrackballCamera::zoom(float steps) {
  distance_ *= std::pow(0.85f, steps);
  distance_ = std::clamp(distance_, 0.02f * radius_, 200.0f * radius_);
}

void TrackballCamera::rotateBy(const QQuaternion& q) { rotation_ = (q * rotation_).normalized(); }

QMatrix4x4 TrackballCamera::viewMatrix() const {
  QMatrix4x4 m;
  m.translate(0, 0, -distance_);
  m.rotate(rotation_);
  m.translate(-target_);
  return m;
}

QMatrix4x4 TrackballCamera::projectionMatrix(float aspect) const {
  QMatrix4x4 p;
  const float nearPlane = std::max(1e-4f, distance_ - 3.0f * radius_);
  const float farPlane = distance_ + 3.0f * radius_;
  p.perspective(fovDeg_, aspect > 0 ? aspect : 1.0f, std::max(nearPlane, distance_ * 0.01f), farPlane);
  return p;
}

QVector3D TrackballCamera::eye() const { return target_ + rotation_.conjugated().rotatedVector({0, 0, distance_}); }

void TrackballCamera::setState(const QVector3D& target, float distance, const QQuaternion& rotation) {
  target_ = target;
  distance_ = distance;
  rotation_ = rotation.normalized();
}

} // namespace spheremorph::ui
