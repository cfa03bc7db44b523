// SPDX-License-Identifier: GPL-3.0-or-later
#include "meshqa/experiment.h"

#include <glob.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "meshqa/registry.h"
#include "meshqa/results_table.h"

namespace meshqa {
namespace fs = std::filesystem;

SpecError::SpecError(std::vector<std::string> problems)
    : Error(problems.empty() ? "bad experiment spec" : problems.front()), problems_(std::move(problems)) {}

namespace {

using nlohmann::ordered_json;

bool is_mesh_file(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl";
}

bool has_glob_characters(const std::string& text) { return text.find_first_of("*?[") != std::string::npos; }

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

std::string kind_of(const ordered_json& j) {
  if (j.is_object()) return "an object";
  if (j.is_array()) return "a list";
  if (j.is_string()) return "a string";
  if (j.is_boolean()) return "true or false";
  if (j.is_number()) return "a number";
  return "null";
}

class SpecReader {
 public:
  SpecReader(std::string source, fs::path base, const PluginRegistry& registry)
      : source_(std::move(source)), base_(std::move(base)), registry_(registry) {}

  ExperimentSpec read(const std::string& text) {
    ExperimentSpec spec;
    spec.source = source_;
    ordered_json j;
    try {
      j = ordered_json::parse(text);
    } catch (const ordered_json::exception& e) {  // parse_error, or out_of_range for a number too large
      throw SpecError({source_ + ": not valid JSON: " + e.what()});
    }
    if (!j.is_object()) throw SpecError({source_ + ": the spec must be a JSON object, not " + kind_of(j)});
    check_keys(j, "", {"name", "description", "models", "distortions", "metrics", "pairs"});
    spec.name = string_at(j, "name", "").value_or(fs::path(source_).stem().string());
    spec.description = string_at(j, "description", "").value_or("");
    if (j.contains("models")) spec.models = read_models(j.at("models"), "models");
    if (j.contains("pairs")) spec.pairs = read_pairs(j.at("pairs"), "pairs");
    if (j.contains("distortions")) spec.distortions = read_distortions(j.at("distortions"), spec.models);
    if (j.contains("metrics")) spec.metrics = read_metrics(j.at("metrics"));
    check_shape(j, spec);
    if (!problems_.empty()) throw SpecError(problems_);
    return spec;
  }

 private:
  void problem(const std::string& path, const std::string& text) {
    problems_.push_back(source_ + ": " + (path.empty() ? "" : path + ": ") + text);
  }

  void check_keys(const ordered_json& object, const std::string& path, std::initializer_list<const char*> allowed) {
    std::vector<std::string> names(allowed.begin(), allowed.end());
    for (const auto& [key, value] : object.items())
      if (std::find(names.begin(), names.end(), key) == names.end())
        problem(path.empty() ? key : path + "." + key, "unknown key (expected one of: " + joined(names) + ")");
  }

  std::optional<std::string> string_at(const ordered_json& object, const char* key, const std::string& path) {
    if (!object.contains(key)) return std::nullopt;
    const ordered_json& v = object.at(key);
    if (v.is_string()) return v.get<std::string>();
    problem(path.empty() ? key : path + "." + key, "must be a string, not " + kind_of(v));
    return std::nullopt;
  }

  // Files named by a path, a folder (its mesh files) or a glob, sorted; a problem
  // when there are none.
  std::vector<std::string> expand(const std::string& pattern, const std::string& path) {
    const fs::path full = (base_ / pattern).lexically_normal();
    std::vector<std::string> files;
    std::error_code ec;
    if (has_glob_characters(pattern)) {
      glob_t found{};
      if (::glob(full.c_str(), 0, nullptr, &found) == 0)
        for (std::size_t i = 0; i < found.gl_pathc; ++i)
          if (fs::is_regular_file(found.gl_pathv[i], ec) && is_mesh_file(found.gl_pathv[i]))
            files.emplace_back(found.gl_pathv[i]);
      ::globfree(&found);
      if (files.empty()) problem(path, "'" + pattern + "' matches no mesh file (.off .obj .ply .stl)");
    } else if (fs::is_directory(full, ec)) {
      for (const auto& entry : fs::directory_iterator(full, ec))
        if (entry.is_regular_file() && is_mesh_file(entry.path())) files.push_back(entry.path().string());
      if (files.empty()) problem(path, "the folder '" + pattern + "' holds no mesh file (.off .obj .ply .stl)");
    } else if (fs::is_regular_file(full, ec)) {
      files.push_back(full.string());
    } else {
      problem(path, "no such file: " + full.string());
    }
    std::sort(files.begin(), files.end());
    return files;
  }

  std::vector<ModelSpec> read_models(const ordered_json& j, const std::string& path) {
    std::vector<ModelSpec> models;
    if (j.is_string()) {
      for (const auto& f : expand(j.get<std::string>(), path)) models.push_back({fs::path(f).stem().string(), f});
    } else if (j.is_array()) {
      for (std::size_t i = 0; i < j.size(); ++i) read_model_entry(j[i], path + "[" + std::to_string(i) + "]", models);
    } else {
      problem(path, "must be a file, folder or glob, or a list of them, not " + kind_of(j));
    }
    if (models.empty() && problems_.empty()) problem(path, "no model");
    check_unique(models, path, "model name", [](const ModelSpec& m) { return m.name; });
    return models;
  }

  void read_model_entry(const ordered_json& e, const std::string& path, std::vector<ModelSpec>& models) {
    if (e.is_string()) {
      for (const auto& f : expand(e.get<std::string>(), path)) models.push_back({fs::path(f).stem().string(), f});
      return;
    }
    if (!e.is_object()) return problem(path, "must be a file name or {\"name\", \"file\"}, not " + kind_of(e));
    check_keys(e, path, {"name", "file"});
    const auto file = string_at(e, "file", path);
    if (!file) return problem(path, "needs a \"file\"");
    const std::vector<std::string> files = expand(*file, path + ".file");
    const auto name = string_at(e, "name", path);
    if (name && files.size() > 1)
      return problem(path + ".name", "one name for " + std::to_string(files.size()) + " files; drop the name");
    for (const auto& f : files) models.push_back({name ? *name : fs::path(f).stem().string(), f});
  }

  std::vector<PairSpec> read_pairs(const ordered_json& j, const std::string& path) {
    std::vector<PairSpec> pairs;
    if (j.is_string()) {
      const fs::path file = (base_ / j.get<std::string>()).lexically_normal();
      std::error_code ec;
      if (!fs::is_regular_file(file, ec)) {
        problem(path, "no such file: " + file.string());
        return pairs;
      }
      pairs = file.extension() == ".json" ? pairs_from_json_file(file, path) : pairs_from_csv(file, path);
    } else if (j.is_array()) {
      for (std::size_t i = 0; i < j.size(); ++i)
        read_pair_entry(j[i], path + "[" + std::to_string(i) + "]", base_, pairs);
    } else {
      problem(path, "must be a CSV or JSON file, or a list of {\"reference\", \"distorted\", ...}, not " + kind_of(j));
    }
    if (pairs.empty() && problems_.empty()) problem(path, "no pair");
    check_unique(pairs, path, "pair name", [](const PairSpec& p) { return p.name; });
    return pairs;
  }

  std::string existing_file(const fs::path& folder, const std::string& name, const std::string& path) {
    const fs::path file = (folder / name).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) problem(path, "no such file: " + file.string());
    return file.string();
  }

  void read_pair_entry(const ordered_json& e, const std::string& path, const fs::path& folder,
                       std::vector<PairSpec>& pairs) {
    if (!e.is_object()) return problem(path, "must be {\"reference\", \"distorted\", ...}, not " + kind_of(e));
    check_keys(e, path, {"reference", "distorted", "mos", "group", "name"});
    const auto reference = string_at(e, "reference", path);
    const auto distorted = string_at(e, "distorted", path);
    if (!reference || !distorted) return problem(path, "needs \"reference\" and \"distorted\"");
    PairSpec pair;
    pair.reference = existing_file(folder, *reference, path + ".reference");
    pair.distorted = existing_file(folder, *distorted, path + ".distorted");
    pair.name = string_at(e, "name", path).value_or(fs::path(*distorted).stem().string());
    pair.group = string_at(e, "group", path).value_or("");
    if (e.contains("mos")) {
      if (e.at("mos").is_number())
        pair.mos = e.at("mos").get<double>();
      else
        problem(path + ".mos", "must be a number, not " + kind_of(e.at("mos")));
    }
    pairs.push_back(std::move(pair));
  }

  std::vector<PairSpec> pairs_from_json_file(const fs::path& file, const std::string& path) {
    std::ifstream in(file, std::ios::binary);
    std::vector<PairSpec> pairs;
    try {
      const ordered_json j = ordered_json::parse(in);
      if (!j.is_array()) {
        problem(path, file.string() + ": must hold a list of pairs");
        return pairs;
      }
      for (std::size_t i = 0; i < j.size(); ++i)
        read_pair_entry(j[i], file.string() + ": [" + std::to_string(i) + "]", file.parent_path(), pairs);
    } catch (const ordered_json::exception& e) {
      problem(path, file.string() + ": not valid JSON: " + e.what());
    }
    return pairs;
  }

  // Columns reference, distorted (required), mos, group, name; paths relative to
  // the CSV file's folder.
  std::vector<PairSpec> pairs_from_csv(const fs::path& file, const std::string& path) {
    std::vector<PairSpec> pairs;
    CsvTable csv;
    try {
      csv = read_csv(file.string());
    } catch (const Error& e) {
      problem(path, e.what());
      return pairs;
    }
    for (const auto& column : csv.header)
      if (column != "reference" && column != "distorted" && column != "mos" && column != "group" && column != "name")
        problem(path,
                file.string() + ": unknown column '" + column + "' (expected reference, distorted, mos, group, name)");
    if (!csv.has_column("reference") || !csv.has_column("distorted")) {
      problem(path, file.string() + ": needs the columns reference and distorted");
      return pairs;
    }
    for (std::size_t i = 0; i < csv.rows.size(); ++i) {
      const auto& row = csv.rows[i];
      auto cell = [&](const char* name) { return csv.has_column(name) ? row[csv.column(name)] : std::string(); };
      const std::string where = file.string() + ": line " + std::to_string(i + 2);
      PairSpec pair;
      pair.reference = existing_file(file.parent_path(), cell("reference"), where + ", reference");
      pair.distorted = existing_file(file.parent_path(), cell("distorted"), where + ", distorted");
      pair.name = cell("name").empty() ? fs::path(cell("distorted")).stem().string() : cell("name");
      pair.group = cell("group");
      if (!cell("mos").empty()) {
        pair.mos = parse_number(cell("mos"));
        if (!std::isfinite(pair.mos)) problem(where + ", mos", "'" + cell("mos") + "' is not a number");
      }
      pairs.push_back(std::move(pair));
    }
    return pairs;
  }

  // A JSON value for a declared parameter, typed and range-checked by its declaration.
  std::optional<ParamValue> read_value(const ordered_json& v, const ParamSpec& spec, const std::string& path) {
    try {
      ParamValue value;
      if (v.is_string())
        value = parse_value(spec, v.get<std::string>());
      else if (spec.type == ParamType::Bool && v.is_boolean())
        value = v.get<bool>();
      else if (spec.type == ParamType::Int && v.is_number_integer())
        value = v.get<std::int64_t>();
      else if (spec.type == ParamType::Int && v.is_number() && v.get<double>() == std::floor(v.get<double>())) {
        // Past ±2^63 no integer holds it, and the conversion would be undefined.
        const double number = v.get<double>();
        if (!(std::abs(number) < 9223372036854775808.0)) {
          problem(path, "must be an integer, and " + v.dump() + " is too large for one");
          return std::nullopt;
        }
        value = static_cast<std::int64_t>(number);
      } else if (spec.type == ParamType::Real && v.is_number())
        value = v.get<double>();
      else {
        problem(path, "must be " + std::string(type_name(spec.type)) + ", not " + kind_of(v));
        return std::nullopt;
      }
      check_value(spec, value);
      return value;
    } catch (const ParameterError& e) {
      problem(path, e.what());
      return std::nullopt;
    }
  }

  const ParamSpec* find_parameter(const ParamList& specs, const std::string& plugin, const std::string& name,
                                  const std::string& path) {
    for (const auto& s : specs)
      if (s.name == name) return &s;
    std::vector<std::string> names;
    for (const auto& s : specs) names.push_back(s.name);
    problem(path, plugin + " has no parameter '" + name + "' (its parameters: " + joined(names) + ")");
    return nullptr;
  }

  ParamGrid read_grid(const ordered_json& j, const ParamList& specs, const std::string& plugin,
                      const std::string& path) {
    ParamGrid grid;
    if (!j.is_object()) {
      problem(path, "must map parameter names to a value or a list of values, not " + kind_of(j));
      return grid;
    }
    for (const auto& [name, values] : j.items()) {
      const std::string where = path + "." + name;
      const ParamSpec* spec = find_parameter(specs, plugin, name, where);
      if (!spec) continue;
      if (values.is_array() && values.empty()) problem(where, "an empty list of values");
      const std::vector<ordered_json> items =
          values.is_array() ? values.get<std::vector<ordered_json>>() : std::vector<ordered_json>{values};
      for (std::size_t i = 0; i < items.size(); ++i)
        if (auto v = read_value(items[i], *spec, values.is_array() ? where + "[" + std::to_string(i) + "]" : where))
          grid[name].push_back(*v);
    }
    return grid;
  }

  std::vector<std::string> plugin_ids(bool metrics) const {
    std::vector<std::string> ids;
    if (metrics)
      for (const auto& m : registry_.metrics()) ids.push_back(m->info().id);
    else
      for (const auto& f : registry_.filters()) ids.push_back(f->info().id);
    return ids;
  }

  std::vector<DistortionSpec> read_distortions(const ordered_json& j, const std::vector<ModelSpec>& models) {
    std::vector<DistortionSpec> out;
    if (!j.is_array()) {
      problem("distortions", "must be a list, not " + kind_of(j));
      return out;
    }
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string path = "distortions[" + std::to_string(i) + "]";
      const ordered_json& d = j[i];
      if (!d.is_object()) {
        problem(path, "must be {\"filter\", \"grid\", ...}, not " + kind_of(d));
        continue;
      }
      check_keys(d, path, {"label", "filter", "grid", "grid_per_model"});
      DistortionSpec dist;
      dist.filter = string_at(d, "filter", path).value_or("");
      dist.label = string_at(d, "label", path).value_or(dist.filter);
      const auto filter = registry_.find_filter(dist.filter);
      if (dist.filter.empty())
        problem(path, "needs a \"filter\"");
      else if (!filter)
        problem(path + ".filter",
                "no filter named '" + dist.filter + "' (installed: " + joined(plugin_ids(false)) + ")");
      const ParamList specs = filter ? filter->parameters() : ParamList();
      if (filter && d.contains("grid")) dist.grid = read_grid(d.at("grid"), specs, dist.filter, path + ".grid");
      if (filter && d.contains("grid_per_model")) read_per_model(d.at("grid_per_model"), specs, models, path, dist);
      out.push_back(std::move(dist));
    }
    check_unique(out, "distortions", "distortion label", [](const DistortionSpec& d) { return d.label; });
    return out;
  }

  void read_per_model(const ordered_json& j, const ParamList& specs, const std::vector<ModelSpec>& models,
                      const std::string& path, DistortionSpec& dist) {
    const std::string where = path + ".grid_per_model";
    if (!j.is_object()) return problem(where, "must map model names to grids, not " + kind_of(j));
    for (const auto& item : j.items()) {
      const std::string& model = item.key();
      const ordered_json& grid = item.value();
      const bool known = std::any_of(models.begin(), models.end(), [&](const ModelSpec& m) { return m.name == model; });
      if (!known) problem(where + "." + model, "no model is named '" + model + "'");
      dist.grid_per_model[model] = read_grid(grid, specs, dist.filter, where + "." + model);
    }
  }

  std::vector<MetricSpec> read_metrics(const ordered_json& j) {
    std::vector<MetricSpec> out;
    if (!j.is_array()) {
      problem("metrics", "must be a list, not " + kind_of(j));
      return out;
    }
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string path = "metrics[" + std::to_string(i) + "]";
      const ordered_json& m = j[i];
      MetricSpec metric;
      if (m.is_string()) {
        metric.metric = metric.label = m.get<std::string>();
      } else if (m.is_object()) {
        check_keys(m, path, {"metric", "label", "params"});
        metric.metric = string_at(m, "metric", path).value_or("");
        metric.label = string_at(m, "label", path).value_or(metric.metric);
      } else {
        problem(path, "must be a metric id or {\"metric\", \"label\", \"params\"}, not " + kind_of(m));
        continue;
      }
      const auto plugin = registry_.find_metric(metric.metric);
      if (metric.metric.empty())
        problem(path, "needs a \"metric\"");
      else if (!plugin)
        problem(path + (m.is_object() ? ".metric" : ""),
                "no metric named '" + metric.metric + "' (installed: " + joined(plugin_ids(true)) + ")");
      if (plugin && m.is_object() && m.contains("params")) {
        const ParamGrid given = read_grid(m.at("params"), plugin->parameters(), metric.metric, path + ".params");
        for (const auto& [name, values] : given) {
          if (values.size() == 1)
            metric.parameters[name] = values.front();
          else
            problem(path + ".params." + name, "a metric takes one value per parameter; list it twice with two labels");
        }
      }
      out.push_back(std::move(metric));
    }
    check_unique(out, "metrics", "metric label", [](const MetricSpec& m) { return m.label; });
    return out;
  }

  template <class T, class Name>
  void check_unique(const std::vector<T>& items, const std::string& path, const char* what, Name name) {
    std::set<std::string> seen;
    for (const T& item : items)
      if (!seen.insert(name(item)).second)
        problem(path,
                std::string("duplicate ") + what + " '" + name(item) + "': labels name results, give each its own");
  }

  void check_shape(const ordered_json& j, const ExperimentSpec& spec) {
    if (!j.contains("models") && !j.contains("pairs"))
      problem("", "needs \"models\" (with \"distortions\") or \"pairs\"");
    if (j.contains("models") && !j.contains("distortions")) problem("", "\"models\" need \"distortions\"");
    if (j.contains("distortions") && !j.contains("models")) problem("", "\"distortions\" need \"models\"");
    if (!j.contains("metrics"))
      problem("", "needs \"metrics\"");
    else if (spec.metrics.empty() && problems_.empty())
      problem("metrics", "no metric");
  }

  std::string source_;
  fs::path base_;
  const PluginRegistry& registry_;
  std::vector<std::string> problems_;
};

}  // namespace

ExperimentSpec read_spec(const std::string& file, const PluginRegistry& registry) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  if (!in || fs::is_directory(file, ec)) throw SpecError({file + ": cannot open"});
  std::stringstream text;
  text << in.rdbuf();
  return parse_spec(text.str(), fs::path(file).parent_path().string(), file, registry);
}

ExperimentSpec parse_spec(const std::string& json_text, const std::string& base_dir, const std::string& source,
                          const PluginRegistry& registry) {
  return SpecReader(source, base_dir.empty() ? fs::path(".") : fs::path(base_dir), registry).read(json_text);
}

}  // namespace meshqa
