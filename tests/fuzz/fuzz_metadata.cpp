// SPDX-License-Identifier: GPL-3.0-or-later
// A plugin module's metadata, which the registry reads before any of the module's
// code is loaded: as text, and as the JSON object Qt's plugin loader hands over.
#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdint>
#include <string>

#include "fuzz_common.h"
#include "meshqa/error.h"
#include "meshqa/metadata.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    for (const meshqa::PluginDescription& plugin : meshqa::parse_plugin_list(text))
      meshqa::fuzz::require(!plugin.info.id.empty(), "a plugin without an id was accepted");
  } catch (const meshqa::Error&) {
  }
  const QJsonDocument document = QJsonDocument::fromJson(QByteArray(text.data(), static_cast<int>(text.size())));
  if (!document.isObject()) return 0;
  try {
    (void)meshqa::parse_plugin_list(QJsonObject{{"MetaData", document.object()}});
    (void)meshqa::parse_plugin_list(document.object());
  } catch (const meshqa::Error&) {
  }
  return 0;
}
