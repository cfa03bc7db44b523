// SPDX-License-Identifier: GPL-3.0-or-later
// Trackball camera: orbits a target point at some distance. Plain value type, so
// linked panes just copy it and a session saves it as JSON.
#pragma once

#include <QJsonObject>
#include <QMatrix4x4>
#include <QPointF>
#include <QQuaternion>
#include <QSize>
#include <QVector3D>

namespace meshqa::viewer {

class Camera {
 public:
  // Looks at a sphere (center, radius) from the front, filling the view.
  void fit(const QVector3D& center, float radius);
  // fit() and back to the initial orientation.
  void reset(const QVector3D& center, float radius);
  // Closest distance at which the box, seen in the current orientation, fits a
  // view of that aspect (width / height) with a small margin.
  void fit_box(const QVector3D& lo, const QVector3D& hi, float aspect);

  // Rotation that drags the point under `from` to `to` on a virtual trackball
  // (Bell's: a sphere near the centre, a hyperbolic sheet outside), in widget pixels.
  void rotate(const QPointF& from, const QPointF& to, const QSize& viewport);
  // Moves the target so the scene follows the mouse by (dx, dy) pixels.
  void pan(const QPointF& delta, const QSize& viewport);
  // factor > 1 moves closer.
  void zoom(float factor);
  // Turns the scene around the vertical axis of the view (benchmarks, demos).
  void spin(float degrees);

  QMatrix4x4 view() const;
  QMatrix4x4 projection(float aspect) const;
  // Vertical field of view for that aspect: kFieldOfView, or wider in a portrait
  // view so that the horizontal angle is kFieldOfView.
  static float vertical_fov(float aspect);

  const QQuaternion& rotation() const { return rotation_; }
  const QVector3D& target() const { return target_; }
  float distance() const { return distance_; }

  QJsonObject to_json() const;
  // Keeps the current values for anything missing or invalid.
  void from_json(const QJsonObject& json);

  bool operator==(const Camera& other) const;
  bool operator!=(const Camera& other) const { return !(*this == other); }

  static constexpr float kFieldOfView = 30.0f;  // vertical, degrees

 private:
  QQuaternion rotation_;
  QVector3D target_;
  float distance_ = 3.0f;
  float radius_ = 1.0f;
};

}  // namespace meshqa::viewer
