// SPDX-License-Identifier: GPL-3.0-or-later
// What the fuzz targets share: the name they give their input, the check that an
// error message names it, and a failed invariant as a crash libFuzzer records.
#pragma once

#include <string>

namespace meshqa {
class PluginRegistry;
}

namespace meshqa::fuzz {

// "fuzz" plus the extension of the target's format, from the executable's name
// ("fuzz_read_ply" → "fuzz.ply"); "fuzz.json" for the others.
const std::string& file_name();

// The directory of the running executable (where the plugins are found from).
std::string program_dir();

// The plugins the build makes, loaded once from beside the executable.
const PluginRegistry& built_plugins();

// Aborts with the message when the condition does not hold.
void require(bool condition, const char* what);

// Aborts unless the message starts with file_name() and ": " and says something.
void require_names_file(const std::string& message);

}  // namespace meshqa::fuzz
