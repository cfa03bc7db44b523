// SPDX-License-Identifier: GPL-3.0-or-later
#include "meshqa/registry.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLibrary>
#include <QPluginLoader>
#include <QProcessEnvironment>
#include <algorithm>
#include <mutex>
#include <optional>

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
    auto loader = std::make_unique<QPluginLoader>(QString::fromStdString(file_));
    // All symbols now: a module with an undefined symbol is refused here, with the
    // symbol's name, instead of killing the host when the symbol is first called.
    loader->setLoadHints(QLibrary::ResolveAllSymbolsHint);
    QObject* object = loader->instance();
    auto* module = object ? qobject_cast<PluginModule*>(object) : nullptr;
    if (!object)
      error_ = "cannot be loaded: " + loader->errorString().toStdString();
    else if (!module)
      error_ = "does not implement " MESHQA_PLUGIN_IID;
    else {
      try {
        providers_ = module->providers();
      } catch (const std::exception& e) {
        error_ = std::string("failed while listing its plugins: ") + e.what();
      } catch (...) {
        error_ = "failed while listing its plugins (an exception that is not a std::exception)";
      }
    }
    loader_ = std::move(loader);  // never unloaded
  }

  std::mutex mutex_;
  std::string file_;
  std::unique_ptr<QPluginLoader> loader_;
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

// "org.meshqa.PluginModule/1" → 1; -1 for an IID that is not meshqa's.
int interface_major(const QString& iid) {
  const QString prefix = "org.meshqa.PluginModule/";
  if (!iid.startsWith(prefix)) return -1;
  bool ok = false;
  int major = iid.mid(prefix.size()).section('.', 0, 0).toInt(&ok);
  return ok ? major : -1;
}

// Why the file cannot be a shared library of this platform (ELF here), if it cannot.
std::optional<std::string> not_a_shared_library(const std::string& file) {
  QFile in(QString::fromStdString(file));
  if (!in.open(QIODevice::ReadOnly)) return "cannot be read: " + in.errorString().toStdString();
  if (in.size() == 0) return std::string("an empty file (0 bytes), not a plugin");
#if defined(__linux__)
  if (in.read(4) != QByteArray("\x7f"
                               "ELF",
                               4))
    return std::string("not a shared library (no ELF header)");
#endif
  return std::nullopt;
}

std::string user_plugin_dir() {
  QString data = qEnvironmentVariable("XDG_DATA_HOME");
  if (data.isEmpty()) data = QDir::homePath() + "/.local/share";
  return (data + "/meshqa/plugins").toStdString();
}

}  // namespace

PluginRegistry::PluginRegistry() = default;
PluginRegistry::~PluginRegistry() = default;

std::vector<std::string> PluginRegistry::search_path(const std::vector<std::string>& beside) {
  std::vector<std::string> dirs;
  auto add = [&dirs](const QString& dir) {
    const std::string clean = QDir::cleanPath(dir).toStdString();
    if (std::find(dirs.begin(), dirs.end(), clean) == dirs.end()) dirs.push_back(clean);
  };
  const QString env = qEnvironmentVariable("MESHQA_PLUGIN_PATH");
  for (const QString& dir : env.split(':', Qt::SkipEmptyParts)) add(dir);
  add(QString::fromStdString(user_plugin_dir()));
  for (const std::string& dir : beside) add(QString::fromStdString(dir));
  add(MESHQA_INSTALL_PLUGIN_DIR);
  return dirs;
}

std::vector<std::string> PluginRegistry::default_locations(const std::string& program_dir) {
  QString program = QString::fromStdString(program_dir);
  if (program.isEmpty() && QCoreApplication::instance()) program = QCoreApplication::applicationDirPath();
  std::vector<std::string> beside;
  if (!program.isEmpty()) beside.push_back((program + "/" + MESHQA_PLUGIN_RELDIR).toStdString());
  return search_path(beside);
}

void PluginRegistry::load_default_locations(const std::string& program_dir) {
  load_directories(default_locations(program_dir));
}

void PluginRegistry::load_directories(const std::vector<std::string>& directories) {
  for (const auto& dir : directories) load_directory(dir);
}

void PluginRegistry::load_directory(const std::string& directory) {
  QDir dir(QString::fromStdString(directory));
  if (!dir.exists()) return;
  const auto entries = dir.entryInfoList(QDir::Files | QDir::Readable, QDir::Name);
  for (const QFileInfo& entry : entries)
    if (QLibrary::isLibrary(entry.fileName())) load_file(entry.absoluteFilePath().toStdString());
}

bool PluginRegistry::load_file(const std::string& file) {
  auto problem = [&](const std::string& message) {
    problems_.push_back({file, message});
    return false;
  };
  const std::string canonical = QFileInfo(QString::fromStdString(file)).canonicalFilePath().toStdString();
  if (std::find(module_files_.begin(), module_files_.end(), canonical) != module_files_.end())
    return true;  // the same file found twice on the path
  // Not handed to Qt unless it is a shared library at all: Qt's loader warns on its
  // own channel about an empty or foreign file, on every command.
  if (auto reason = not_a_shared_library(file)) return problem(*reason);
  // The metadata is read without running any of the module's code, so a module
  // built for another interface is refused before it can do harm.
  QPluginLoader reader(QString::fromStdString(file));
  const QJsonObject meta = reader.metaData();
  if (meta.isEmpty()) return problem("not a Qt plugin (" + reader.errorString().toStdString() + ")");
  const QString iid = meta.value("IID").toString();
  const int major = interface_major(iid);
  if (major < 0) return problem("not a meshqa plugin (interface '" + iid.toStdString() + "')");
  const QJsonObject info = meta.value("MetaData").toObject();
  if (major != kInterfaceMajor)
    return problem("built for plugin interface " + std::to_string(major) + ", but this meshqa provides interface " +
                   std::to_string(kInterfaceMajor) + "; rebuild the plugin against this meshqa");
  const QString cgal = info.value("cgal").toString();
  if (cgal != MESHQA_CGAL_VERSION)
    return problem("built against CGAL " + cgal.toStdString() + ", but this meshqa uses CGAL " + MESHQA_CGAL_VERSION +
                   " (the mesh type must be identical); rebuild the plugin");
  std::vector<PluginDescription> plugins;
  try {
    plugins = parse_plugin_list(info);
  } catch (const Error& e) {
    return problem(std::string(e.what()) + "; rebuild the plugin with meshqa_add_plugin()");
  }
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
