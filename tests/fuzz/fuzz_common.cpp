// SPDX-License-Identifier: GPL-3.0-or-later
#include "fuzz_common.h"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "meshqa/registry.h"

namespace meshqa::fuzz {
namespace {

std::filesystem::path executable() {
  std::array<char, 4096> buffer{};
  const ssize_t n = ::readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  return n > 0 ? std::filesystem::path(std::string(buffer.data(), static_cast<std::size_t>(n))) : "fuzz";
}

}  // namespace

const std::string& file_name() {
  static const std::string name = [] {
    const std::string stem = executable().filename().string();
    const std::string prefix = "fuzz_read_";
    if (stem.compare(0, prefix.size(), prefix) == 0) return "fuzz." + stem.substr(prefix.size());
    return std::string("fuzz.json");
  }();
  return name;
}

std::string program_dir() { return executable().parent_path().string(); }

const PluginRegistry& built_plugins() {
  static PluginRegistry plugins;
  static const bool loaded = (plugins.load_default_locations(program_dir()), true);
  (void)loaded;
  return plugins;
}

void require(bool condition, const char* what) {
  if (condition) return;
  std::fprintf(stderr, "invariant broken: %s\n", what);
  std::abort();
}

void require_names_file(const std::string& message) {
  const std::string prefix = file_name() + ": ";
  if (message.size() > prefix.size() && message.compare(0, prefix.size(), prefix) == 0) return;
  std::fprintf(stderr, "the error does not name the file: \"%s\"\n", message.c_str());
  std::abort();
}

}  // namespace meshqa::fuzz
