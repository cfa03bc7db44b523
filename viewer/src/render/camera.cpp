// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/camera.h"

#include <QJsonArray>
#include <QtMath>
#include <algorithm>
#include <cmath>

namespace meshqa::viewer {
namespace {

// Bell's trackball: a sphere of radius 1 near the centre, joined smoothly to a
// hyperbolic sheet, so that dragging outside the sphere still turns the model.
QVector3D trackball_point(const QPointF& p, const QSize& viewport) {
  const float size = static_cast<float>(std::min(viewport.width(), viewport.height()));
  const float x = static_cast<float>(2.0 * p.x() - viewport.width()) / size;
  const float y = static_cast<float>(viewport.height() - 2.0 * p.y()) / size;
  const float d2 = x * x + y * y;
  const float z = d2 <= 0.5f ? std::sqrt(1.0f - d2) : 0.5f / std::sqrt(d2);
  return QVector3D(x, y, z).normalized();
}

QJsonArray to_array(const QVector3D& v) { return {v.x(), v.y(), v.z()}; }

bool finite(float v) { return std::isfinite(v); }

}  // namespace

void Camera::fit(const QVector3D& center, float radius) {
  radius_ = radius > 0 && finite(radius) ? radius : 1.0f;
  target_ = center;
  distance_ = 1.1f * radius_ / std::sin(qDegreesToRadians(kFieldOfView / 2));
}

void Camera::reset(const QVector3D& center, float radius) {
  rotation_ = QQuaternion();
  fit(center, radius);
}

void Camera::rotate(const QPointF& from, const QPointF& to, const QSize& viewport) {
  if (viewport.isEmpty() || from == to) return;
  const QVector3D a = trackball_point(from, viewport);
  const QVector3D b = trackball_point(to, viewport);
  const QVector3D axis = QVector3D::crossProduct(a, b);
  if (axis.lengthSquared() < 1e-12f) return;
  const float angle = qRadiansToDegrees(std::acos(std::clamp(QVector3D::dotProduct(a, b), -1.0f, 1.0f)));
  // The axis is in view space: apply the turn after the current orientation.
  rotation_ = (QQuaternion::fromAxisAndAngle(axis.normalized(), 2 * angle) * rotation_).normalized();
}

void Camera::pan(const QPointF& delta, const QSize& viewport) {
  if (viewport.height() <= 0) return;
  const float world_per_pixel =
      2.0f * distance_ * std::tan(qDegreesToRadians(kFieldOfView / 2)) / static_cast<float>(viewport.height());
  const QQuaternion inverse = rotation_.conjugated();
  const QVector3D right = inverse.rotatedVector(QVector3D(1, 0, 0));
  const QVector3D up = inverse.rotatedVector(QVector3D(0, 1, 0));
  target_ -= right * static_cast<float>(delta.x()) * world_per_pixel;
  target_ += up * static_cast<float>(delta.y()) * world_per_pixel;
}

void Camera::zoom(float factor) {
  if (!(factor > 0) || !finite(factor)) return;
  distance_ = std::clamp(distance_ / factor, radius_ * 0.05f, radius_ * 200.0f);
}

void Camera::spin(float degrees) {
  rotation_ = (QQuaternion::fromAxisAndAngle(QVector3D(0, 1, 0), degrees) * rotation_).normalized();
}

QMatrix4x4 Camera::view() const {
  QMatrix4x4 m;
  m.translate(0, 0, -distance_);
  m.rotate(rotation_);
  m.translate(-target_);
  return m;
}

QMatrix4x4 Camera::projection(float aspect) const {
  // Near and far planes hug the scene's bounding sphere, for depth precision.
  const float near_plane = std::max(distance_ - 2.0f * radius_, distance_ * 0.01f);
  const float far_plane = distance_ + 2.0f * radius_;
  QMatrix4x4 m;
  m.perspective(vertical_fov(aspect), aspect > 0 ? aspect : 1.0f, near_plane, far_plane);
  return m;
}

float Camera::vertical_fov(float aspect) {
  if (!(aspect > 0) || aspect >= 1.0f) return kFieldOfView;
  return qRadiansToDegrees(2.0f * std::atan(std::tan(qDegreesToRadians(kFieldOfView / 2)) / aspect));
}

void Camera::fit_box(const QVector3D& lo, const QVector3D& hi, float aspect) {
  fit((lo + hi) / 2, (hi - lo).length() / 2);
  if (!(aspect > 0)) return;
  const float tan_v = std::tan(qDegreesToRadians(vertical_fov(aspect) / 2));
  const float tan_h = tan_v * aspect;
  float needed = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const QVector3D p((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(), (corner & 4) ? hi.z() : lo.z());
    // View space relative to the target; the eye sits at +distance on z.
    const QVector3D v = rotation_.rotatedVector(p - target_);
    needed = std::max({needed, v.z() + std::abs(v.x()) / tan_h, v.z() + std::abs(v.y()) / tan_v});
  }
  if (needed > 0 && std::isfinite(needed)) distance_ = 1.06f * needed;
}

QJsonObject Camera::to_json() const {
  return {
      {"rotation", QJsonArray{rotation_.scalar(), rotation_.x(), rotation_.y(), rotation_.z()}},
      {"target", to_array(target_)},
      {"distance", distance_},
      {"radius", radius_},
  };
}

void Camera::from_json(const QJsonObject& json) {
  const QJsonArray r = json.value("rotation").toArray();
  if (r.size() == 4) {
    QQuaternion q(static_cast<float>(r[0].toDouble()), static_cast<float>(r[1].toDouble()),
                  static_cast<float>(r[2].toDouble()), static_cast<float>(r[3].toDouble()));
    if (q.length() > 1e-6f) rotation_ = q.normalized();
  }
  const QJsonArray t = json.value("target").toArray();
  if (t.size() == 3)
    target_ = QVector3D(static_cast<float>(t[0].toDouble()), static_cast<float>(t[1].toDouble()),
                        static_cast<float>(t[2].toDouble()));
  const float radius = static_cast<float>(json.value("radius").toDouble(radius_));
  if (radius > 0 && finite(radius)) radius_ = radius;
  const float distance = static_cast<float>(json.value("distance").toDouble(distance_));
  if (distance > 0 && finite(distance)) distance_ = distance;
}

bool Camera::operator==(const Camera& other) const {
  return rotation_ == other.rotation_ && target_ == other.target_ && distance_ == other.distance_ &&
         radius_ == other.radius_;
}

}  // namespace meshqa::viewer
