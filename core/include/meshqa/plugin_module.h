// SPDX-License-Identifier: GPL-3.0-or-later
// How the host finds a plugin module's parts, with no framework between them.
// meshqa_add_plugin() (CMake) generates both from this header, so plugin code only
// defines meshqa::plugin_providers() (see sdk.h):
//  - the module's metadata (interface and CGAL versions, every plugin's id, roles and
//    parameters), JSON written at build time from the same declarations, in an ELF
//    section of its own, which the host reads without loading the module;
//  - one C function, named after the interface's major version, that hands the
//    loaded module's PluginModule to the host.
#pragma once

#include "meshqa/plugin.h"

#define MESHQA_PLUGIN_SECTION ".meshqa_plugin"
// A module of another major version has no function of this name: it cannot be
// called by mistake even where its metadata was not checked.
#define MESHQA_PLUGIN_ENTRY meshqa_plugin_module_v3
#define MESHQA_PLUGIN_STRINGIFY_(name) #name
#define MESHQA_PLUGIN_STRINGIFY(name) MESHQA_PLUGIN_STRINGIFY_(name)
#define MESHQA_PLUGIN_ENTRY_NAME MESHQA_PLUGIN_STRINGIFY(MESHQA_PLUGIN_ENTRY)

extern "C" {
using MeshqaPluginEntry = const meshqa::PluginModule* (*)();
}

// Puts the JSON file's bytes, NUL-terminated, in the module's metadata section (the
// path is a string literal, without quotes or backslashes).
#define MESHQA_EMBED_PLUGIN_METADATA(json_file) \
  asm(".pushsection " MESHQA_PLUGIN_SECTION ",\"a\"\n.incbin \"" json_file "\"\n.byte 0\n.popsection\n")

// Defines the entry function, handing out one ModuleType (a meshqa::PluginModule).
#define MESHQA_DEFINE_PLUGIN_ENTRY(ModuleType)                                                          \
  extern "C" __attribute__((visibility("default"))) const meshqa::PluginModule* MESHQA_PLUGIN_ENTRY() { \
    static const ModuleType module;                                                                     \
    return &module;                                                                                     \
  }
