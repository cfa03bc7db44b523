// SPDX-License-Identifier: GPL-3.0-or-later
// The viewer's saved session, as far as it is read without a window: the checked
// JSON, the models with their steps, the comparison slots, and each step's
// parameter texts parsed against the declaration of the filter it names (the
// plugins the build makes).
#include <QByteArray>
#include <QString>
#include <cstdint>

#include "document/session.h"
#include "fuzz_common.h"
#include "meshqa/error.h"
#include "meshqa/parameters.h"
#include "meshqa/registry.h"

namespace {

void replay_steps(const meshqa::viewer::SessionModel& model) {
  meshqa::fuzz::require(model.current >= 0 && model.current <= static_cast<int>(model.steps.size()),
                        "the current version is outside the model's versions");
  for (const meshqa::viewer::SessionStep& step : model.steps) {
    const auto filter = meshqa::fuzz::built_plugins().find_filter(step.filter_id.toStdString());
    if (!filter) continue;
    try {
      (void)meshqa::resolve_parameters(filter->parameters(), nullptr, step.params);
    } catch (const meshqa::Error&) {
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<int>(size));
  const QString name = QString::fromStdString(meshqa::fuzz::file_name());
  QString error;
  const auto session = meshqa::viewer::parse_session(bytes, name, &error);
  if (!session) {
    meshqa::fuzz::require_names_file(error.toStdString());
    return 0;
  }
  for (const meshqa::viewer::SessionModel& model : meshqa::viewer::session_models(*session)) replay_steps(model);
  for (meshqa::viewer::Role role : {meshqa::viewer::Role::Reference, meshqa::viewer::Role::Distorted})
    (void)meshqa::viewer::session_slot(*session, role);
  return 0;
}
