// SPDX-License-Identifier: GPL-3.0-or-later
// Plugins as functions: the registry's declarations as Python data, filters and
// metrics called by id with keyword arguments checked against those declarations,
// results with their maps as numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.h"
#include "meshqa/evaluation.h"
#include "meshqa/mesh.h"
#include "meshqa/progress.h"
#include "meshqa/registry.h"

namespace meshqa::python {
namespace {

// Python keywords cannot hold '-' nor be reserved words: preserve_boundaries is
// --preserve-boundaries, lambda_ is --lambda.
std::string declared_name(std::string keyword) {
  std::replace(keyword.begin(), keyword.end(), '_', '-');
  if (!keyword.empty() && keyword.back() == '-') keyword.pop_back();
  return keyword;
}
std::string keyword_name(std::string declared) {
  std::replace(declared.begin(), declared.end(), '-', '_');
  if (py::module_::import("keyword").attr("iskeyword")(declared).cast<bool>()) declared += '_';
  return declared;
}

py::object value_object(const ParamValue& v) {
  return std::visit([](const auto& x) { return py::cast(x); }, v);
}

py::dict parameter_dict(const ParamSpec& s) {
  py::dict d;
  d["name"] = keyword_name(s.name);
  d["flag"] = "--" + s.name;
  d["type"] = type_name(s.type);
  d["label"] = s.label;
  d["default"] = s.default_for_mesh ? py::object(py::none()) : value_object(s.default_value);
  d["default_description"] = s.default_for_mesh ? s.default_description : format_value(s.default_value);
  d["min"] = s.min ? py::cast(*s.min) : py::none();
  d["max"] = s.max ? py::cast(*s.max) : py::none();
  d["choices"] = s.choices;
  d["unit"] = s.unit;
  d["help"] = s.help;
  return d;
}

py::dict plugin_dict(const PluginInfo& info, const ParamList& params, const MetricInfo* metric) {
  py::dict d;
  d["id"] = info.id;
  d["kind"] = metric ? "metric" : "filter";
  d["name"] = info.name;
  d["version"] = info.version;
  d["description"] = info.description;
  d["citation"] = info.citation;
  d["help"] = info.help;
  d["cost"] = info.cost;  // seconds per million vertices, what sweeps balance shards by
  d["cost_per_call"] = info.cost_per_call;
  d["memory_per_vertex"] = info.memory;
  py::list requirements;
  for (Requirement r : info.requirements) requirements.append(requirement_text(r));
  d["requirements"] = requirements;
  d["role"] = metric ? "metric" : role_name(info.role);
  d["strength"] = keyword_name(info.strength);
  if (metric) {
    d["direction"] = metric->direction == ScoreDirection::HigherIsBetter ? "higher is better" : "lower is better";
    d["unit"] = metric->unit;
    d["best"] = metric->best;
    d["worst"] = metric->worst;
  }
  py::list ps;
  for (const ParamSpec& s : params) ps.append(parameter_dict(s));
  d["parameters"] = ps;
  d["source"] = registry().source_of(info.id);
  return d;
}

// A keyword argument, typed by the parameter's declaration.
ParamValue typed_value(const ParamSpec& spec, const py::handle& v, const std::string& plugin) {
  const std::string where = plugin + ": " + keyword_name(spec.name);
  const bool is_bool = py::isinstance<py::bool_>(v) ||
                       py::str(py::type::of(v)).cast<std::string>().find("numpy.bool") != std::string::npos;
  const bool is_integer = !is_bool && (py::isinstance<py::int_>(v) || py::hasattr(v, "__index__"));
  switch (spec.type) {
    case ParamType::Bool:
      if (is_bool) return v.cast<bool>();
      break;
    case ParamType::Int:
      if (is_integer) return py::reinterpret_borrow<py::object>(v).attr("__index__")().cast<std::int64_t>();
      break;
    case ParamType::Real:
      if (!is_bool && (is_integer || py::isinstance<py::float_>(v) || py::hasattr(v, "__float__")))
        return py::reinterpret_borrow<py::object>(v).attr("__float__")().cast<double>();
      break;
    case ParamType::Choice:
      if (py::isinstance<py::str>(v)) return v.cast<std::string>();
      break;
  }
  throw py::type_error(where + " must be " +
                       (spec.type == ParamType::Choice ? "one of the strings listed" : type_name(spec.type)) +
                       ", not " + py::str(py::type::of(v).attr("__name__")).cast<std::string>());
}

std::map<std::string, ParamValue> given_values(const ParamList& specs, const py::kwargs& kwargs,
                                               const std::string& plugin) {
  std::map<std::string, ParamValue> given;
  for (const auto& [key, value] : kwargs) {
    const std::string name = declared_name(key.cast<std::string>());
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == name; });
    if (spec == specs.end()) {
      std::string names;
      for (const auto& s : specs) names += (names.empty() ? "" : ", ") + keyword_name(s.name);
      throw py::type_error(plugin + "() got an unexpected keyword argument '" + key.cast<std::string>() +
                           "'; its parameters: " + (names.empty() ? "none" : names));
    }
    given[name] = typed_value(*spec, value, plugin);
  }
  return given;
}

// The maps hand their values over to numpy without a copy.
py::array_t<double> as_array(std::vector<double>&& values) {
  auto* owned = new std::vector<double>(std::move(values));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>({static_cast<py::ssize_t>(owned->size())}, {sizeof(double)}, owned->data(),
                             free_when_done);
}

py::dict result_dict(MetricResult&& r) {
  py::dict scalars;
  for (const Scalar& s : r.scalars) scalars[py::str(s.name)] = py::make_tuple(s.value, s.unit, s.description);
  py::list maps;
  for (VertexMap& m : r.maps) {
    py::dict map;
    map["name"] = m.name;
    map["domain"] = domain_name(m.domain);
    map["unit"] = m.unit;
    map["values"] = as_array(std::move(m.values));
    maps.append(map);
  }
  py::dict d;
  d["metric"] = r.metric;
  d["scalars"] = scalars;
  d["headline"] = r.scalars.empty() ? std::string() : r.scalars.front().name;
  d["maps"] = maps;
  d["notes"] = r.notes;
  d["seconds"] = r.seconds;
  return d;
}

const Mesh& mesh_of(const py::handle& h, const char* role) {
  try {
    return *h.cast<const PyMesh&>().mesh;
  } catch (const py::cast_error&) {
    throw py::type_error(std::string(role) + " must be a meshqa.Mesh (meshqa.load or meshqa.Mesh(vertices, faces))");
  }
}

PyMesh run_filter_py(const std::string& id, const py::handle& input, const py::object& progress,
                     std::optional<int> threads, const py::kwargs& kwargs) {
  const auto filter = registry().find_filter(id);
  if (!filter) throw py::value_error("no filter named '" + id + "' (meshqa.plugins() lists them)");
  const Mesh& mesh = mesh_of(input, "the input");
  const auto given = given_values(filter->parameters(), kwargs, id);
  auto out = std::make_shared<Mesh>();
  run_interruptible(
      [&](Progress& p) {
        Progress stage(p, filter->info().name);
        *out = run_filter(*filter, mesh, resolve_parameters(filter->parameters(), &mesh, given), stage);
      },
      progress, threads);
  return {std::move(out), id + "(" + input.cast<const PyMesh&>().source + ")", {}};
}

// The meshes' sources ("bunny.off", "laplacian(bunny.off)") name them in reasons.
PairLabels labels_of(const py::handle& ref, const py::handle& dist) {
  return {ref.cast<const PyMesh&>().source, dist.cast<const PyMesh&>().source};
}

py::dict run_metric_py(const std::string& id, const py::handle& ref, const py::handle& dist, const py::object& progress,
                       std::optional<int> threads, const py::kwargs& kwargs) {
  const auto metric = registry().find_metric(id);
  if (!metric) throw py::value_error("no metric named '" + id + "' (meshqa.plugins() lists them)");
  const Mesh& reference = mesh_of(ref, "the reference");
  const Mesh& distorted = mesh_of(dist, "the distorted mesh");
  const auto given = given_values(metric->parameters(), kwargs, id);
  MetricResult result;
  run_interruptible(
      [&](Progress& p) {
        Progress stage(p, metric->info().name);
        result = run_metric(*metric, reference, distorted, resolve_parameters(metric->parameters(), &reference, given),
                            stage, labels_of(ref, dist));
      },
      progress, threads);
  return result_dict(std::move(result));
}

py::list evaluate_py(const py::handle& ref, const py::handle& dist, const std::optional<std::vector<std::string>>& ids,
                     const py::object& progress, std::optional<int> threads) {
  const Mesh& reference = mesh_of(ref, "the reference");
  const Mesh& distorted = mesh_of(dist, "the distorted mesh");
  std::vector<MetricRequest> requests;
  if (!ids)
    requests = every_metric(registry());
  else
    for (const auto& id : *ids) {
      auto metric = registry().find_metric(id);
      if (!metric) throw py::value_error("no metric named '" + id + "' (meshqa.plugins() lists them)");
      requests.push_back({metric, {}});
    }
  std::vector<Evaluation> evaluations;
  const PairLabels labels = labels_of(ref, dist);
  run_interruptible([&](Progress& p) { evaluations = evaluate(reference, distorted, requests, p, {}, labels); },
                    progress, threads);
  py::list out;
  for (std::size_t i = 0; i < evaluations.size(); ++i) {
    Evaluation& e = evaluations[i];
    const MetricInfo& info = requests[i].metric->info();
    py::dict row;
    row["metric"] = e.metric;
    row["status"] = status_name(e.status);
    row["reason"] = e.reason;
    row["unit"] = info.unit;
    row["direction"] = info.direction == ScoreDirection::HigherIsBetter ? "higher is better" : "lower is better";
    row["result"] = e.result ? py::object(result_dict(std::move(*e.result))) : py::object(py::none());
    out.append(row);
  }
  return out;
}

}  // namespace

void bind_plugins(py::module_& m) {
  m.def("plugins", [] {
    py::list out;
    for (const auto& f : registry().filters()) out.append(plugin_dict(f->info(), f->parameters(), nullptr));
    for (const auto& mt : registry().metrics()) out.append(plugin_dict(mt->info(), mt->parameters(), &mt->info()));
    return out;
  });
  m.def("plugin_problems", [] {
    py::list out;
    for (const auto& p : registry().problems()) out.append(py::make_tuple(p.file, p.message));
    return out;
  });
  m.def("plugin_folders", [] {
    return PluginRegistry::search_path({});  // beside the module: see registry()
  });
  m.def("filter", &run_filter_py, py::arg("id"), py::arg("mesh"), py::kw_only(), py::arg("progress") = py::none(),
        py::arg("threads") = py::none());
  m.def("metric", &run_metric_py, py::arg("id"), py::arg("reference"), py::arg("distorted"), py::kw_only(),
        py::arg("progress") = py::none(), py::arg("threads") = py::none());
  m.def("evaluate", &evaluate_py, py::arg("reference"), py::arg("distorted"), py::arg("metrics") = py::none(),
        py::kw_only(), py::arg("progress") = py::none(), py::arg("threads") = py::none());
}

}  // namespace meshqa::python
