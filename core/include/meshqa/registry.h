// SPDX-License-Identifier: GPL-3.0-or-later
// Finds plugin modules and lists their plugins from the modules' metadata; a
// module's code is loaded only when one of its plugins first runs. Every front end
// (CLI, viewer, Python, tests) goes through it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "meshqa/export.h"
#include "meshqa/plugin.h"

namespace meshqa {

struct LoadProblem {
  std::string file;
  std::string message;  // one line, meant for the user
};

class MESHQA_CORE_EXPORT PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  // Directories searched by load_default_locations(), in order: each entry of
  // MESHQA_PLUGIN_PATH (':'-separated), the per-user folder
  // ($XDG_DATA_HOME/meshqa/plugins, by default ~/.local/share/meshqa/plugins), the
  // plugin directory beside the running program (build tree and install tree have
  // the same layout) and that of the install prefix. `program_dir` is the folder of
  // the running program (empty: none is searched beside it).
  static std::vector<std::string> default_locations(const std::string& program_dir = {});
  void load_default_locations(const std::string& program_dir = {});
  // The same order with other folders in the place of the one beside the program
  // (the Python module looks beside itself).
  static std::vector<std::string> search_path(const std::vector<std::string>& beside);
  void load_directories(const std::vector<std::string>& directories);

  // Registers every module in the directory (not recursive). A module that cannot
  // be used is recorded in problems() and the others still register.
  void load_directory(const std::string& directory);
  // Reads the module's metadata and registers its plugins; the code is loaded (with
  // every symbol resolved) when one of them first runs, and a module that then fails
  // to load makes that call throw an Error naming the file. Returns false (and
  // records why) when the file is not a usable meshqa module.
  bool load_file(const std::string& file);

  // Adds providers directly (tests; statically linked plugins).
  void add(std::shared_ptr<const Filter> filter, const std::string& source = "built-in");
  void add(std::shared_ptr<const Metric> metric, const std::string& source = "built-in");

  const std::vector<LoadProblem>& problems() const { return problems_; }
  const std::vector<std::shared_ptr<const Filter>>& filters() const { return filters_; }
  const std::vector<std::shared_ptr<const Metric>>& metrics() const { return metrics_; }
  std::shared_ptr<const Filter> find_filter(const std::string& id) const;
  std::shared_ptr<const Metric> find_metric(const std::string& id) const;
  // The module file an id was loaded from ("built-in" for add()).
  std::string source_of(const std::string& id) const;

 private:
  bool id_taken(const std::string& id, const std::string& file);
  std::vector<std::string> module_files_;  // canonical paths of the registered modules
  std::vector<std::shared_ptr<const Filter>> filters_;
  std::vector<std::shared_ptr<const Metric>> metrics_;
  std::vector<std::pair<std::string, std::string>> sources_;  // id → file
  std::vector<LoadProblem> problems_;
};

}  // namespace meshqa
