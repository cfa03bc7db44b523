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
#define MESHQA_PLUGIN_ENTRY_NAME "meshqa_plugin_module_v3"

extern "C" {
using MeshqaPluginEntry = const meshqa::PluginModule* (*)();
}
