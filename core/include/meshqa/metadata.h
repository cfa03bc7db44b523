// SPDX-License-Identifier: GPL-3.0-or-later
// The metadata of a plugin module: what each of its plugins is (id, kind, info,
// requirements, roles) and its parameter declarations. meshqa_add_plugin() writes it
// at build time from the plugins' own declarations and embeds it in the module; the
// registry reads it without loading the module, and loads the module only when a
// plugin first runs.
#pragma once

#include <string>
#include <vector>

#include "meshqa/export.h"
#include "meshqa/parameters.h"
#include "meshqa/plugin.h"

namespace meshqa {

// JSON text: {"interfaceMajor", "interfaceMinor", "cgal", "plugins": [{"kind", "id", ..., "parameters": [...]}]}.
MESHQA_CORE_EXPORT std::string module_metadata(const Providers& providers);

// For the program the build runs: writes module_metadata() to `file`; returns the
// process exit code and says why on stderr when it fails.
MESHQA_CORE_EXPORT int write_module_metadata(const Providers& providers, const std::string& file);

struct PluginDescription {
  bool is_metric = false;
  MetricInfo info;  // a filter's description fills only the PluginInfo part
  // Parameters whose default depends on the mesh carry default_description but no
  // function: the registry asks the loaded plugin for those.
  ParamList parameters;
};

// The "plugins" list of module_metadata() text. \throw Error naming what is wrong.
MESHQA_CORE_EXPORT std::vector<PluginDescription> parse_plugin_list(const std::string& json_text);
// A module's metadata: the versions it was built for, and its plugins.
struct ModuleDescription {
  int interface_major = -1;  // -1: the metadata names none
  std::string cgal;
  // Read only when both versions are this meshqa's: a module built for others may
  // describe its plugins otherwise.
  std::vector<PluginDescription> plugins;
};

// Throws Error where the text is not a module's metadata.
MESHQA_CORE_EXPORT ModuleDescription parse_module_metadata(const std::string& json_text);

}  // namespace meshqa
