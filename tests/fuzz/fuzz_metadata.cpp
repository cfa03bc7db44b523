// SPDX-License-Identifier: GPL-3.0-or-later
// A plugin module's metadata, which the registry reads before any of the module's
// code is loaded: the plugin list alone, and the whole module's description.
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
  try {
    const meshqa::ModuleDescription module = meshqa::parse_module_metadata(text);
    meshqa::fuzz::require(module.plugins.empty() || module.interface_major == meshqa::kInterfaceMajor,
                          "plugins read from metadata of another interface");
    for (const meshqa::PluginDescription& plugin : module.plugins)
      meshqa::fuzz::require(!plugin.info.id.empty(), "a plugin without an id was accepted");
  } catch (const meshqa::Error&) {
  }
  return 0;
}
