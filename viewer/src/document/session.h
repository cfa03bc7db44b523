// SPDX-License-Identifier: GPL-3.0-or-later
// Saved sessions: the model files, how each version was made from the previous
// one (filter and parameters, so the history is rebuilt on load), the comparison
// pair, the camera and the display settings, as one JSON file.
#pragma once

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "document/document.h"

namespace meshqa::viewer {

constexpr int kSessionFormat = 1;

inline const char* session_role_key(Role role) { return role == Role::Reference ? "reference" : "distorted"; }

struct SessionState {
  const Document* document = nullptr;
  QJsonObject view;  // CompareView::state()
  bool colour_all = false;
  QString metric;
  QString map;
  QString smoothing_filter;
};

struct SessionStep {
  QString filter_id;
  QString label;
  std::map<std::string, std::string> params;  // as text, parsed against the filter's declaration
};

struct SessionModel {
  QString name;
  QString path;
  std::vector<SessionStep> steps;  // versions 1, 2, ...
  int current = 0;
};

QJsonObject session_json(const SessionState& state);
// Atomic write; false with the reason on failure.
bool write_session(const QString& file, const SessionState& state, QString* error);
std::optional<QJsonObject> read_session(const QString& file, QString* error);
// The same for the file's bytes; `file` names them in the error.
std::optional<QJsonObject> parse_session(const QByteArray& bytes, const QString& file, QString* error);

std::vector<SessionModel> session_models(const QJsonObject& session);
// A side of the comparison with the model given by its position in the file.
SlotRef session_slot(const QJsonObject& session, Role role);

}  // namespace meshqa::viewer
