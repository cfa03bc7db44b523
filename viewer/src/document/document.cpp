// SPDX-License-Identifier: GPL-3.0-or-later
#include "document/document.h"

#include <QStringList>
#include <algorithm>

#include "meshqa/plugin.h"
#include "meshqa/progress.h"

#include "render/mesh_arrays.h"

namespace meshqa::viewer {

QString describe_values(const ParamList& specs, const ParamValues& values, const Mesh* mesh) {
  QStringList parts;
  for (const ParamSpec& spec : specs) {
    if (!values.has(spec.name)) continue;
    const ParamValue& v = values.get(spec.name);
    // Switches only when they differ from the default; every number, as it sets the strength.
    if (spec.type == ParamType::Bool && v == default_value(spec, mesh)) continue;
    parts << QStringLiteral("%1=%2").arg(QString::fromStdString(spec.name), QString::fromStdString(format_value(v)));
  }
  return parts.isEmpty() ? QStringLiteral("(defaults)") : parts.join(QLatin1Char(' '));
}

// "laplacian factor=0.3 iterations=10": how a filter made a version.
QString filter_label(const Filter& filter, const ParamValues& params, const Mesh* input) {
  return QStringLiteral("%1 %2").arg(QString::fromStdString(filter.info().id),
                                     describe_values(filter.parameters(), params, input));
}

// What the filter makes of `input`, as a version that remembers the filter and its
// parameters, so that a saved session can make it again.
Version filtered_version(const Filter& filter, const MeshPtr& input, const ParamValues& params, Progress& progress,
                         const QString& label) {
  MeshPtr output = apply_filter(filter, *input, params, progress);
  progress.check_cancel();
  Version v = make_version(std::move(output), label);
  v.filter_id = QString::fromStdString(filter.info().id);
  v.params = params.all();
  return v;
}

Version make_version(MeshPtr mesh, const QString& label, std::shared_ptr<const RenderData> render) {
  Version v;
  v.render = render ? std::move(render) : make_render_data(*mesh);
  v.vertices = vertex_count(*mesh);
  v.faces = face_count(*mesh);
  v.mesh = std::move(mesh);
  v.label = label;
  return v;
}

Document::Document(QObject* parent) : QObject(parent) {}

Model* Document::find(int id) {
  for (Model& m : models_)
    if (m.id == id) return &m;
  return nullptr;
}

const Model* Document::model(int id) const {
  for (const Model& m : models_)
    if (m.id == id) return &m;
  return nullptr;
}

const Version* Document::resolve(Role role) const {
  const SlotRef s = slot(role);
  const Model* m = model(s.model);
  if (!m || m->versions.empty()) return nullptr;
  const int index = s.version < 0 ? m->current : std::min<int>(s.version, static_cast<int>(m->versions.size()) - 1);
  return &m->versions[static_cast<std::size_t>(index)];
}

Document::Snapshot Document::snapshot() const {
  auto serial = [](const Version* v) { return v ? v->serial : 0; };
  return {serial(resolve(Role::Reference)), serial(resolve(Role::Distorted))};
}

// Serials rather than pointers: adding a version may move the others in memory.
void Document::finish_change(const Snapshot& before) {
  Q_EMIT modelsChanged();
  const Snapshot after = snapshot();
  if (after.reference != before.reference || after.distorted != before.distorted) Q_EMIT comparisonChanged();
}

int Document::add_model(const QString& name, const QString& path, Version first, std::optional<Role> side) {
  const Snapshot before = snapshot();
  if (first.serial == 0) first.serial = next_serial();
  Model m;
  m.id = next_id_++;
  m.name = name;
  m.path = path;
  m.versions.push_back(std::move(first));
  models_.push_back(std::move(m));
  const int id = models_.back().id;
  if (models_.size() == 1) {
    reference_ = {id, 0};
    distorted_ = {id, -1};
  } else if (side == Role::Reference) {
    reference_ = {id, -1};
    if (distorted_.model == id) distorted_ = {models_.front().id, -1};
  } else {
    // One model compared with itself had its reference pinned to the file as
    // loaded; with a second model the reference follows its current version.
    if (reference_.model == distorted_.model) reference_ = {reference_.model, -1};
    distorted_ = {id, -1};
  }
  finish_change(before);
  return id;
}

void Document::remove_model(int id) {
  const Snapshot before = snapshot();
  models_.erase(std::remove_if(models_.begin(), models_.end(), [id](const Model& m) { return m.id == id; }),
                models_.end());
  fix_slots();
  finish_change(before);
}

// Slots that point at a removed model or a dropped version move to something that exists.
void Document::fix_slots() {
  for (SlotRef* s : {&reference_, &distorted_}) {
    const Model* m = model(s->model);
    if (!m) {
      *s = models_.empty() ? SlotRef{} : SlotRef{models_.front().id, -1};
      continue;
    }
    if (s->version >= static_cast<int>(m->versions.size())) s->version = -1;
  }
}

void Document::push_version(int model_id, Version version) {
  Model* m = find(model_id);
  if (!m) return;
  const Snapshot before = snapshot();
  if (version.serial == 0) version.serial = next_serial();
  m->versions.resize(static_cast<std::size_t>(m->current) + 1);
  m->versions.push_back(std::move(version));
  m->current = static_cast<int>(m->versions.size()) - 1;
  fix_slots();
  finish_change(before);
}

void Document::set_current(int model_id, int version) {
  Model* m = find(model_id);
  if (!m || version < 0 || version >= static_cast<int>(m->versions.size()) || version == m->current) return;
  const Snapshot before = snapshot();
  m->current = version;
  finish_change(before);
}

bool Document::can_undo(int model_id) const {
  const Model* m = model(model_id);
  return m && m->current > 0;
}

bool Document::can_redo(int model_id) const {
  const Model* m = model(model_id);
  return m && m->current + 1 < static_cast<int>(m->versions.size());
}

bool Document::undo(int model_id) {
  if (!can_undo(model_id)) return false;
  set_current(model_id, model(model_id)->current - 1);
  return true;
}

bool Document::redo(int model_id) {
  if (!can_redo(model_id)) return false;
  set_current(model_id, model(model_id)->current + 1);
  return true;
}

void Document::set_slot(Role role, SlotRef slot) {
  if (slot.model >= 0 && !model(slot.model)) return;
  const Snapshot before = snapshot();
  (role == Role::Reference ? reference_ : distorted_) = slot;
  fix_slots();
  finish_change(before);
}

int Document::active_model() const {
  if (model(distorted_.model)) return distorted_.model;
  if (model(reference_.model)) return reference_.model;
  return -1;
}

QString Document::describe(Role role) const {
  const SlotRef s = slot(role);
  const Model* m = model(s.model);
  const Version* v = resolve(role);
  if (!m || !v) return QString();
  return version_title(*m, static_cast<std::size_t>(v - m->versions.data()));
}

QString version_title(const Model& model, std::size_t version) {
  return QStringLiteral("%1 · v%2 %3").arg(model.name).arg(version).arg(model.versions[version].label);
}

}  // namespace meshqa::viewer
