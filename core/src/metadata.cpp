// SPDX-License-Identifier: GPL-3.0-or-later
#include "meshqa/metadata.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "meshqa/error.h"
#include "meshqa/result.h"

namespace meshqa {
namespace {

using nlohmann::ordered_json;

constexpr Requirement kRequirements[] = {Requirement::TriangleMesh,      Requirement::Manifold,
                                         Requirement::SameVertexCount,   Requirement::SameConnectivity,
                                         Requirement::FiniteCoordinates, Requirement::DistortedMayBePoints};
constexpr const char* kRequirementNames[] = {"triangle-mesh",     "manifold",           "same-vertex-count",
                                             "same-connectivity", "finite-coordinates", "distorted-may-be-points"};
constexpr FilterRole kRoles[] = {FilterRole::General, FilterRole::Smoothing, FilterRole::Distortion,
                                 FilterRole::Remeshing};

const char* requirement_key(Requirement r) { return kRequirementNames[static_cast<int>(r)]; }

Requirement requirement_from_key(const std::string& key) {
  for (std::size_t i = 0; i < std::size(kRequirements); ++i)
    if (key == kRequirementNames[i]) return kRequirements[i];
  throw Error("unknown requirement '" + key + "'");
}

FilterRole role_from_name(const std::string& name) {
  for (FilterRole role : kRoles)
    if (name == role_name(role)) return role;
  throw Error("unknown role '" + name + "'");
}

ParamType type_from_name(const std::string& name) {
  for (ParamType t : {ParamType::Bool, ParamType::Int, ParamType::Real, ParamType::Choice})
    if (name == type_name(t)) return t;
  throw Error("unknown parameter type '" + name + "'");
}

// JSON has no infinity: the ends of a score range may be "inf" / "-inf".
ordered_json number(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(format_number(v)); }
double number(const ordered_json& j) {
  if (!j.is_string()) return j.get<double>();
  const std::string text = j.get<std::string>();
  if (text == "inf") return HUGE_VAL;
  if (text == "-inf") return -HUGE_VAL;
  throw Error("'" + text + "' is not a number");
}

ordered_json value_json(const ParamValue& v) {
  return std::visit([](const auto& x) { return ordered_json(x); }, v);
}

ParamValue value_from_json(ParamType type, const ordered_json& j) {
  switch (type) {
    case ParamType::Bool:
      return j.get<bool>();
    case ParamType::Int:
      return j.get<std::int64_t>();
    case ParamType::Real:
      return j.get<double>();
    case ParamType::Choice:
      return j.get<std::string>();
  }
  return {};
}

ordered_json parameter_json(const ParamSpec& s) {
  ordered_json p{{"name", s.name}, {"type", type_name(s.type)}, {"label", s.label}, {"help", s.help}};
  p["default"] = value_json(s.default_value);
  if (s.default_for_mesh) p["mesh_default"] = s.default_description;
  if (s.min) p["min"] = *s.min;
  if (s.max) p["max"] = *s.max;
  if (!s.choices.empty()) p["choices"] = s.choices;
  if (!s.unit.empty()) p["unit"] = s.unit;
  return p;
}

ParamSpec parameter_from_json(const ordered_json& p) {
  ParamSpec s;
  s.name = p.at("name").get<std::string>();
  s.type = type_from_name(p.at("type").get<std::string>());
  s.label = p.value("label", "");
  s.help = p.value("help", "");
  s.default_value = value_from_json(s.type, p.at("default"));
  s.default_description = p.value("mesh_default", "");
  if (p.contains("min")) s.min = p.at("min").get<double>();
  if (p.contains("max")) s.max = p.at("max").get<double>();
  if (p.contains("choices")) s.choices = p.at("choices").get<std::vector<std::string>>();
  s.unit = p.value("unit", "");
  // What the dialogs, flags and specs generated from it rely on.
  if (s.name.empty()) throw Error("a parameter has no name");
  if (s.type == ParamType::Choice && s.choices.empty()) throw Error("parameter '" + s.name + "' has no choices");
  if (s.min && s.max && !(*s.min <= *s.max)) throw Error("parameter '" + s.name + "' has a minimum above its maximum");
  if (s.default_description.empty()) check_value(s, s.default_value);
  return s;
}

ordered_json plugin_json(const PluginInfo& info, const ParamList& params, const MetricInfo* metric) {
  ordered_json j{{"kind", metric ? "metric" : "filter"},
                 {"id", info.id},
                 {"name", info.name},
                 {"version", info.version},
                 {"description", info.description},
                 {"citation", info.citation},
                 {"help", info.help}};
  j["requirements"] = ordered_json::array();
  for (Requirement r : info.requirements) j["requirements"].push_back(requirement_key(r));
  j["cost"] = info.cost;
  j["cost_per_call"] = info.cost_per_call;
  if (info.memory > 0) j["memory"] = info.memory;
  if (metric) {
    j["score"] = {{"direction", metric->direction == ScoreDirection::HigherIsBetter ? "higher" : "lower"},
                  {"unit", metric->unit},
                  {"best", number(metric->best)},
                  {"worst", number(metric->worst)}};
  } else {
    j["role"] = role_name(info.role);
    if (!info.strength.empty()) j["strength"] = info.strength;
  }
  j["parameters"] = ordered_json::array();
  for (const ParamSpec& s : params) j["parameters"].push_back(parameter_json(s));
  return j;
}

PluginDescription plugin_from_json(const ordered_json& j) {
  PluginDescription d;
  const std::string kind = j.at("kind").get<std::string>();
  if (kind != "filter" && kind != "metric") throw Error("unknown plugin kind '" + kind + "'");
  d.is_metric = kind == "metric";
  MetricInfo& i = d.info;
  i.id = j.at("id").get<std::string>();
  if (i.id.empty()) throw Error("a plugin has no id");
  i.name = j.at("name").get<std::string>();
  i.version = j.at("version").get<std::string>();
  i.description = j.value("description", "");
  i.citation = j.value("citation", "");
  i.help = j.value("help", "");
  for (const auto& r : j.at("requirements")) i.requirements.push_back(requirement_from_key(r.get<std::string>()));
  i.cost = j.value("cost", 1.0);
  i.cost_per_call = j.value("cost_per_call", 0.0);
  i.memory = j.value("memory", 0.0);
  if (d.is_metric) {
    const auto& score = j.at("score");
    i.direction = score.at("direction").get<std::string>() == "higher" ? ScoreDirection::HigherIsBetter
                                                                       : ScoreDirection::LowerIsBetter;
    i.unit = score.value("unit", "");
    i.best = number(score.at("best"));
    i.worst = number(score.at("worst"));
  } else {
    i.role = role_from_name(j.value("role", "general"));
    i.strength = j.value("strength", "");
  }
  for (const auto& p : j.at("parameters")) d.parameters.push_back(parameter_from_json(p));
  return d;
}

std::vector<PluginDescription> plugins_from(const ordered_json& j) {
  try {
    std::vector<PluginDescription> out;
    for (const auto& p : j.at("plugins")) out.push_back(plugin_from_json(p));
    return out;
  } catch (const ordered_json::exception& e) {
    throw Error(std::string("bad plugin metadata: ") + e.what());
  }
}

}  // namespace

std::string module_metadata(const Providers& providers) {
  ordered_json plugins = ordered_json::array();
  for (const auto& f : providers.filters) plugins.push_back(plugin_json(f->info(), f->parameters(), nullptr));
  for (const auto& m : providers.metrics) plugins.push_back(plugin_json(m->info(), m->parameters(), &m->info()));
  ordered_json out{{"interfaceMajor", kInterfaceMajor},
                   {"interfaceMinor", kInterfaceMinor},
                   {"cgal", MESHQA_CGAL_VERSION},
                   {"plugins", plugins}};
  return out.dump(2) + "\n";
}

int write_module_metadata(const Providers& providers, const std::string& file) {
  try {
    const std::string text = module_metadata(providers);
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw Error(file + ": cannot write");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "meshqa plugin metadata: %s\n", e.what());
    return 1;
  }
}

namespace {

ordered_json parse_metadata_text(const std::string& json_text) {
  try {
    return ordered_json::parse(json_text);
  } catch (const ordered_json::exception& e) {
    throw Error(std::string("bad plugin metadata: ") + e.what());
  }
}

}  // namespace

std::vector<PluginDescription> parse_plugin_list(const std::string& json_text) {
  return plugins_from(parse_metadata_text(json_text));
}

ModuleDescription parse_module_metadata(const std::string& json_text) {
  const ordered_json j = parse_metadata_text(json_text);
  if (!j.is_object()) throw Error("bad plugin metadata: not a JSON object");
  ModuleDescription module;
  const auto major = j.find("interfaceMajor");
  if (major != j.end() && major->is_number_integer()) {
    const auto value = major->get<std::int64_t>();
    if (value >= 0 && value <= std::numeric_limits<int>::max()) module.interface_major = static_cast<int>(value);
  }
  const auto cgal = j.find("cgal");
  if (cgal != j.end() && cgal->is_string()) module.cgal = cgal->get<std::string>();
  if (module.interface_major == kInterfaceMajor && module.cgal == MESHQA_CGAL_VERSION) module.plugins = plugins_from(j);
  return module;
}

}  // namespace meshqa
