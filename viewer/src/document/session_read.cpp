// SPDX-License-Identifier: GPL-3.0-or-later
// Reading a saved session back: checked JSON, then the models and their steps as
// plain values the window replays. Needs QtCore only.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <algorithm>

#include "document/session.h"

namespace meshqa::viewer {

std::optional<QJsonObject> read_session(const QString& file, QString* error) {
  QFile in(file);
  if (!in.open(QIODevice::ReadOnly)) {
    if (error) *error = QStringLiteral("%1: %2").arg(file, in.errorString());
    return std::nullopt;
  }
  return parse_session(in.readAll(), file, error);
}

std::optional<QJsonObject> parse_session(const QByteArray& bytes, const QString& file, QString* error) {
  QJsonParseError parse;
  const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parse);
  if (parse.error != QJsonParseError::NoError || !doc.isObject()) {
    if (error) *error = QStringLiteral("%1: not a session file (%2)").arg(file, parse.errorString());
    return std::nullopt;
  }
  const QJsonObject session = doc.object();
  if (session.value("format").toString() != QLatin1String("meshqa-viewer-session")) {
    if (error) *error = QStringLiteral("%1: not a meshqa viewer session").arg(file);
    return std::nullopt;
  }
  if (session.value("version").toInt() > kSessionFormat) {
    if (error)
      *error =
          QStringLiteral("%1: written by a newer viewer (format %2)").arg(file).arg(session.value("version").toInt());
    return std::nullopt;
  }
  return session;
}

std::vector<SessionModel> session_models(const QJsonObject& session) {
  std::vector<SessionModel> out;
  for (const QJsonValue& value : session.value("models").toArray()) {
    const QJsonObject m = value.toObject();
    SessionModel model;
    model.name = m.value("name").toString();
    model.path = m.value("path").toString();
    for (const QJsonValue& s : m.value("versions").toArray()) {
      const QJsonObject step = s.toObject();
      SessionStep st;
      st.filter_id = step.value("filter").toString();
      st.label = step.value("label").toString();
      const QJsonObject params = step.value("params").toObject();
      for (auto it = params.begin(); it != params.end(); ++it)
        st.params[it.key().toStdString()] = it.value().toString().toStdString();
      model.steps.push_back(std::move(st));
    }
    model.current = std::clamp(m.value("current").toInt(), 0, static_cast<int>(model.steps.size()));
    out.push_back(std::move(model));
  }
  return out;
}

SlotRef session_slot(const QJsonObject& session, Role role) {
  const QJsonObject s = session.value(QLatin1String(session_role_key(role))).toObject();
  return {s.value("model").toInt(-1), s.value("version").toInt(-1)};
}

}  // namespace meshqa::viewer
