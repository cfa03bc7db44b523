// SPDX-License-Identifier: GPL-3.0-or-later
#include "meshqa/registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <optional>

#include "elf_section.h"
#include "meshqa/error.h"
#include "meshqa/mesh.h"
#include "meshqa/metadata.h"
#include "meshqa/plugin_module.h"

namespace meshqa {
namespace {

// One module file, loaded on first use and then kept loaded: filters and metrics
// handed out as shared_ptr may outlive the registry.
class ModuleHandle {
 public:
  explicit ModuleHandle(std::string file) : file_(std::move(file)) {}

  const Providers& providers() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!providers_ && error_.empty()) load();
    if (!providers_) throw Error("plugin " + file_ + ": " + error_);
    return *providers_;
  }

  template <class T>
  std::shared_ptr<const T> find(const std::string& id) {
    const Providers& p = providers();
    if constexpr (std::is_same_v<T, Filter>) {
      for (const auto& f : p.filters)
        if (f->info().id == id) return f;
    } else {
      for (const auto& m : p.metrics)
        if (m->info().id == id) return m;
    }
    throw Error("plugin " + file_ + ": its metadata lists '" + id + "' but its code does not provide it; rebuild it");
  }

 private:
  void load() {
    // All symbols now: a module with an undefined symbol is refused here, with the
    // symbol's name, instead of killing the host when the symbol is first called.
    // Never unloaded: its plugins may be in use anywhere.
    void* handle = dlopen(file_.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      error_ = std::string("cannot be loaded: ") + (why ? why : "unknown reason");
      return;
    }
    auto entry = reinterpret_cast<MeshqaPluginEntry>(dlsym(handle, MESHQA_PLUGIN_ENTRY_NAME));
    if (!entry) {
      error_ = "does not define " MESHQA_PLUGIN_ENTRY_NAME "(); rebuild it with meshqa_add_plugin()";
      return;
    }
    try {
      const PluginModule* module = entry();
      if (!module) throw Error("its module is missing");
      providers_ = module->providers();
    } catch (const std::exception& e) {
      error_ = std::string("failed while listing its plugins: ") + e.what();
    } catch (...) {
      error_ = "failed while listing its plugins (an exception that is not a std::exception)";
    }
  }

  std::mutex mutex_;
  std::string file_;
  std::optional<Providers> providers_;
  std::string error_;
};

// The declarations from the metadata, with the mesh-dependent defaults asked of the
// loaded plugin (only they need its code).
template <class T>
ParamList lazy_parameters(const ParamList& declared, const std::shared_ptr<ModuleHandle>& module,
                          const std::string& id) {
  ParamList specs = declared;
  for (ParamSpec& spec : specs) {
    if (spec.default_description.empty()) continue;
    spec.default_for_mesh = [module, id, name = spec.name](const Mesh& mesh) -> ParamValue {
      for (const ParamSpec& real : module->find<T>(id)->parameters())
        if (real.name == name && real.default_for_mesh) return real.default_for_mesh(mesh);
      throw Error("plugin '" + id + "' no longer declares a mesh-dependent default for '" + name + "'");
    };
  }
  return specs;
}

class LazyFilter final : public Filter {
 public:
  LazyFilter(std::shared_ptr<ModuleHandle> module, const PluginDescription& d)
      : module_(std::move(module)), info_(d.info), params_(lazy_parameters<Filter>(d.parameters, module_, d.info.id)) {}
  const PluginInfo& info() const override { return info_; }
  ParamList parameters() const override { return params_; }
  Mesh apply(const Mesh& input, const ParamValues& params, Progress& progress) const override {
    return module_->find<Filter>(info_.id)->apply(input, params, progress);
  }

 private:
  std::shared_ptr<ModuleHandle> module_;
  PluginInfo info_;
  ParamList params_;
};

class LazyMetric final : public Metric {
 public:
  LazyMetric(std::shared_ptr<ModuleHandle> module, const PluginDescription& d)
      : module_(std::move(module)), info_(d.info), params_(lazy_parameters<Metric>(d.parameters, module_, d.info.id)) {}
  const MetricInfo& info() const override { return info_; }
  ParamList parameters() const override { return params_; }
  MetricResult compute(const Mesh& reference, const Mesh& distorted, const ParamValues& params,
                       Progress& progress) const override {
    return module_->find<Metric>(info_.id)->compute(reference, distorted, params, progress);
  }

 private:
  std::shared_ptr<ModuleHandle> module_;
  MetricInfo info_;
  ParamList params_;
};

// Far above any module's metadata; a bound for a corrupt or hostile file.
constexpr std::size_t kMaxMetadataBytes = std::size_t{16} << 20;

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

std::string user_plugin_dir() {
  std::string data = environment("XDG_DATA_HOME");
  if (data.empty()) {
    const std::string home = environment("HOME");
    data = home + "/.local/share";  // no HOME: /.local/share
  }
  return data + "/meshqa/plugins";
}

// The folder as written, without "." or ".." steps or a trailing slash.
std::string clean_path(const std::string& dir) {
  std::string clean = std::filesystem::path(dir).lexically_normal().string();
  while (clean.size() > 1 && clean.back() == '/') clean.pop_back();
  return clean.empty() ? "." : clean;
}

// A shared library's name: "x.so" or "x.so.1.2".
bool is_library_name(const std::string& name) {
  const std::size_t at = name.rfind(".so");
  if (at == std::string::npos || at == 0) return false;
  for (std::size_t i = at + 3; i < name.size(); ++i)
    if (!(std::isdigit(static_cast<unsigned char>(name[i])) || (name[i] == '.' && i + 1 < name.size()))) return false;
  return true;
}

}  // namespace

PluginRegistry::PluginRegistry() = default;
PluginRegistry::~PluginRegistry() = default;

std::vector<std::string> PluginRegistry::search_path(const std::vector<std::string>& beside) {
  std::vector<std::string> dirs;
  auto add = [&dirs](const std::string& dir) {
    const std::string clean = clean_path(dir);
    if (std::find(dirs.begin(), dirs.end(), clean) == dirs.end()) dirs.push_back(clean);
  };
  const std::string env = environment("MESHQA_PLUGIN_PATH");
  for (std::size_t start = 0; start <= env.size();) {
    const std::size_t end = std::min(env.find(':', start), env.size());
    if (end > start) add(env.substr(start, end - start));
    start = end + 1;
  }
  add(user_plugin_dir());
  for (const std::string& dir : beside) add(dir);
  add(MESHQA_INSTALL_PLUGIN_DIR);
  return dirs;
}

std::vector<std::string> PluginRegistry::default_locations(const std::string& program_dir) {
  std::vector<std::string> beside;
  if (!program_dir.empty()) beside.push_back(program_dir + "/" + MESHQA_PLUGIN_RELDIR);
  return search_path(beside);
}

void PluginRegistry::load_default_locations(const std::string& program_dir) {
  load_directories(default_locations(program_dir));
}

void PluginRegistry::load_directories(const std::vector<std::string>& directories) {
  for (const auto& dir : directories) load_directory(dir);
}

void PluginRegistry::load_directory(const std::string& directory) {
  std::error_code ec;
  std::vector<std::filesystem::path> files;
  // A folder that cannot be listed (absent, or gone half-way) gives what was listed.
  for (std::filesystem::directory_iterator it(directory, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code type_error;
    if (it->is_regular_file(type_error) && is_library_name(it->path().filename().string())) files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());  // by name: the same order on every machine
  for (const std::filesystem::path& file : files) load_file(std::filesystem::absolute(file, ec).string());
}

bool PluginRegistry::load_file(const std::string& file) {
  auto problem = [&](const std::string& message) {
    problems_.push_back({file, message});
    return false;
  };
  std::error_code ec;
  std::string canonical = std::filesystem::canonical(file, ec).string();
  if (ec) canonical = file;
  if (std::find(module_files_.begin(), module_files_.end(), canonical) != module_files_.end())
    return true;  // the same file found twice on the path
  if (std::filesystem::file_size(file, ec) == 0 && !ec) return problem("an empty file (0 bytes), not a plugin");
  // The metadata is read without running any of the module's code, so a module
  // built for another interface is refused before it can do harm.
  const detail::ElfSection section = detail::read_elf_section(file, MESHQA_PLUGIN_SECTION, kMaxMetadataBytes);
  if (!section.problem.empty()) return problem(section.problem);
  if (!section.found) {
    // Qt 6 keeps a plugin's metadata in a note, Qt 5 in a section of its own.
    if (detail::read_elf_section(file, ".note.qt.metadata", kMaxMetadataBytes).found ||
        detail::read_elf_section(file, ".qtmetadata", kMaxMetadataBytes).found)
      return problem("built for plugin interface 2 or older (a Qt plugin), but this meshqa provides interface " +
                     std::to_string(kInterfaceMajor) + "; rebuild the plugin against this meshqa");
    return problem("not a meshqa plugin (no " MESHQA_PLUGIN_SECTION " section)");
  }
  ModuleDescription module_description;
  try {
    // The section ends with the NUL the module's source adds.
    module_description = parse_module_metadata(section.contents.substr(0, section.contents.find('\0')));
  } catch (const Error& e) {
    return problem(std::string(e.what()) + "; rebuild the plugin with meshqa_add_plugin()");
  }
  const int major = module_description.interface_major;
  if (major < 0) return problem("not a meshqa plugin (its metadata names no interface version)");
  if (major != kInterfaceMajor)
    return problem("built for plugin interface " + std::to_string(major) + ", but this meshqa provides interface " +
                   std::to_string(kInterfaceMajor) + "; rebuild the plugin against this meshqa");
  if (module_description.cgal != MESHQA_CGAL_VERSION)
    return problem("built against CGAL " + module_description.cgal + ", but this meshqa uses CGAL " +
                   MESHQA_CGAL_VERSION + " (the mesh type must be identical); rebuild the plugin");
  const std::vector<PluginDescription>& plugins = module_description.plugins;
  auto module = std::make_shared<ModuleHandle>(file);
  std::size_t provided = 0;
  for (const PluginDescription& d : plugins) {
    if (id_taken(d.info.id, file)) continue;
    if (d.is_metric)
      metrics_.push_back(std::make_shared<LazyMetric>(module, d));
    else
      filters_.push_back(std::make_shared<LazyFilter>(module, d));
    sources_.emplace_back(d.info.id, file);
    ++provided;
  }
  module_files_.push_back(canonical);
  return provided > 0;
}

bool PluginRegistry::id_taken(const std::string& id, const std::string& file) {
  std::string owner = source_of(id);
  if (owner.empty()) return false;
  problems_.push_back({file, "provides '" + id + "', which " + owner + " already provides; ignored"});
  return true;
}

void PluginRegistry::add(std::shared_ptr<const Filter> filter, const std::string& source) {
  if (id_taken(filter->info().id, source)) return;
  sources_.emplace_back(filter->info().id, source);
  filters_.push_back(std::move(filter));
}

void PluginRegistry::add(std::shared_ptr<const Metric> metric, const std::string& source) {
  if (id_taken(metric->info().id, source)) return;
  sources_.emplace_back(metric->info().id, source);
  metrics_.push_back(std::move(metric));
}

std::shared_ptr<const Filter> PluginRegistry::find_filter(const std::string& id) const {
  for (const auto& f : filters_)
    if (f->info().id == id) return f;
  return nullptr;
}

std::shared_ptr<const Metric> PluginRegistry::find_metric(const std::string& id) const {
  for (const auto& m : metrics_)
    if (m->info().id == id) return m;
  return nullptr;
}

std::string PluginRegistry::source_of(const std::string& id) const {
  for (const auto& [known, file] : sources_)
    if (known == id) return file;
  return {};
}

}  // namespace meshqa
