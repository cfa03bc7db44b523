// SPDX-License-Identifier: GPL-3.0-or-later
#include "document/session.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include "document/save_file.h"

namespace meshqa::viewer {
namespace {

QJsonObject version_json(const Version& v) {
  QJsonObject params;
  for (const auto& [name, value] : v.params)
    params.insert(QString::fromStdString(name), QString::fromStdString(format_value(value)));
  return {{"filter", v.filter_id}, {"label", v.label}, {"params", params}};
}

// Position of a model in the file, from its id.
int model_index(const Document& document, int id) {
  const auto& models = document.models();
  for (std::size_t i = 0; i < models.size(); ++i)
    if (models[i].id == id) return static_cast<int>(i);
  return -1;
}

}  // namespace

QJsonObject session_json(const SessionState& state) {
  QJsonArray models;
  for (const Model& m : state.document->models()) {
    QJsonArray steps;
    for (std::size_t v = 1; v < m.versions.size(); ++v) steps.append(version_json(m.versions[v]));
    models.append(QJsonObject{
        {"name", m.name}, {"path", QFileInfo(m.path).absoluteFilePath()}, {"versions", steps}, {"current", m.current}});
  }
  QJsonObject session{{"format", "meshqa-viewer-session"},
                      {"version", kSessionFormat},
                      {"models", models},
                      {"view", state.view},
                      {"colour_all", state.colour_all},
                      {"selected", QJsonObject{{"metric", state.metric}, {"map", state.map}}},
                      {"smoothing_filter", state.smoothing_filter}};
  for (Role role : {Role::Reference, Role::Distorted}) {
    const SlotRef s = state.document->slot(role);
    session.insert(QLatin1String(session_role_key(role)),
                   QJsonObject{{"model", model_index(*state.document, s.model)}, {"version", s.version}});
  }
  return session;
}

bool write_session(const QString& file, const SessionState& state, QString* error) {
  return save_file(file, QJsonDocument(session_json(state)).toJson(QJsonDocument::Indented), error);
}

}  // namespace meshqa::viewer
