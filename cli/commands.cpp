// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.h"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "maps.h"
#include "meshqa/error.h"
#include "meshqa/evaluation.h"
#include "meshqa/io.h"
#include "meshqa/mesh.h"
#include "meshqa/mesh_check.h"
#include "meshqa/progress.h"
#include "meshqa/registry.h"
#include "meshqa/result.h"
#include "terminal.h"

namespace meshqa::cli {
namespace {

using nlohmann::ordered_json;

// A Progress wired to the terminal bar and to Ctrl+C for the duration of a verb.
class Job {
 public:
  explicit Job(const Arguments& args) : bar_(args.quiet()), progress_(bar_.sink()) {
    install_interrupt_handler(progress_);
  }
  ~Job() { remove_interrupt_handler(); }
  Progress& progress() { return progress_; }
  void done() { bar_.finish(); }

 private:
  ProgressBar bar_;
  Progress progress_;
};

void print(const std::string& text) { std::fputs(text.c_str(), stdout); }

void warn_load_problems(const PluginRegistry& registry) {
  for (const auto& p : registry.problems())
    std::fprintf(stderr, "meshqa: warning: plugin %s: %s\n", p.file.c_str(), p.message.c_str());
}

std::shared_ptr<const Filter> filter_or_throw(const PluginRegistry& registry, const std::string& id) {
  if (auto f = registry.find_filter(id)) return f;
  warn_load_problems(registry);
  throw Error("no filter named '" + id + "' (meshqa list shows the available plugins)");
}

std::shared_ptr<const Metric> metric_or_throw(const PluginRegistry& registry, const std::string& id) {
  if (auto m = registry.find_metric(id)) return m;
  warn_load_problems(registry);
  throw Error("no metric named '" + id + "' (meshqa list shows the available plugins)");
}

ordered_json params_json(const ParamList& specs) {
  ordered_json out = ordered_json::array();
  for (const auto& s : specs) {
    ordered_json p;
    p["name"] = s.name;
    p["type"] = type_name(s.type);
    p["label"] = s.label;
    p["default"] = s.default_for_mesh ? s.default_description : format_value(s.default_value);
    if (s.min) p["min"] = *s.min;
    if (s.max) p["max"] = *s.max;
    if (!s.choices.empty()) p["choices"] = s.choices;
    if (!s.unit.empty()) p["unit"] = s.unit;
    p["help"] = s.help;
    out.push_back(std::move(p));
  }
  return out;
}

// The plugin a `filter`/`metric` line names, so that the line can be parsed
// against its parameters.
struct PluginOnLine {
  const PluginInfo* info = nullptr;
  ParamList params;
};

PluginOnLine plugin_on_line(const VerbDecl& verb, const PluginRegistry& registry,
                            const std::vector<std::string>& words) {
  PluginOnLine found;
  const auto id = first_positional(verb, words);
  if (!id) return found;
  if (verb.plugin == PluginArgument::Filter) {
    if (auto f = registry.find_filter(*id)) return {&f->info(), f->parameters()};
    if (!asks_for_help(words)) filter_or_throw(registry, *id);
  } else {
    if (auto m = registry.find_metric(*id)) return {&m->info(), m->parameters()};
    if (!asks_for_help(words)) metric_or_throw(registry, *id);
  }
  return found;
}

// Inside a Slurm job, the CPUs the job was given: a task that spread over every core
// of a shared node would slow its neighbours and itself.
std::optional<int> slurm_cpus() {
  if (!std::getenv("SLURM_JOB_ID")) return std::nullopt;
  for (const char* name : {"SLURM_CPUS_PER_TASK", "SLURM_CPUS_ON_NODE"}) {
    const char* text = std::getenv(name);
    int n = 0;
    if (text && std::from_chars(text, text + std::strlen(text), n).ec == std::errc() && n > 0) return n;
  }
  return std::nullopt;
}

std::unique_ptr<tbb::global_control> thread_limit(const Arguments& args) {
  auto threads = args.threads();
  if (!threads) threads = slurm_cpus();
  if (!threads) return nullptr;
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                               static_cast<std::size_t>(*threads));
}

bool needs_registry(const std::string& verb) {
  return verb == "list" || verb == "help" || verb == "filter" || verb == "metric" || verb == "compare" ||
         verb == "sweep" || verb == "bench";
}

}  // namespace

std::filesystem::path program_file() {
  static const std::filesystem::path file = [] {
    std::error_code ec;
    std::filesystem::path found = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) throw Error("cannot find this program's own file (/proc/self/exe): " + ec.message());
    return found;
  }();
  return file;
}

std::string program_folder() { return program_file().parent_path().string(); }

int run_verb(const VerbDecl& verb, const std::vector<std::string>& words) {
  std::unique_ptr<PluginRegistry> registry;
  if (needs_registry(verb.name)) {
    registry = std::make_unique<PluginRegistry>();
    registry->load_default_locations(program_folder());
  }
  PluginOnLine plugin;
  if (verb.plugin != PluginArgument::None) plugin = plugin_on_line(verb, *registry, words);
  const Arguments args = parse_arguments(verb, words, plugin.info ? &plugin.params : nullptr);
  if (args.help) {
    print(verb_help(verb, plugin.info, plugin.info ? &plugin.params : nullptr));
    return 0;
  }
  const auto limit = thread_limit(args);
  if (verb.name == "list") return run_list(*registry, args);
  if (verb.name == "help") return run_help(*registry, args);
  if (verb.name == "info") return run_info(args);
  if (verb.name == "filter") return run_filter(*registry, args);
  if (verb.name == "metric") return run_metric(*registry, args);
  if (verb.name == "compare") return run_compare(*registry, args);
  if (verb.name == "sweep") return run_sweep_command(*registry, args);
  if (verb.name == "merge") return run_merge(args);
  if (verb.name == "correlate") return run_correlate(args);
  if (verb.name == "bench") return run_bench(*registry, args);
  if (verb.name == "plot") return run_plot_tool(args);
  throw UsageError("unknown command '" + verb.name + "'");
}

int run_list(PluginRegistry& registry, const Arguments& args) {
  warn_load_problems(registry);
  if (args.flag("json")) {
    ordered_json out;
    out["filters"] = ordered_json::array();
    out["metrics"] = ordered_json::array();
    for (const auto& f : registry.filters())
      out["filters"].push_back({{"id", f->info().id},
                                {"name", f->info().name},
                                {"version", f->info().version},
                                {"role", role_name(f->info().role)},
                                {"strength", f->info().strength},
                                {"citation", f->info().citation},
                                {"file", registry.source_of(f->info().id)}});
    for (const auto& m : registry.metrics())
      out["metrics"].push_back({{"id", m->info().id},
                                {"name", m->info().name},
                                {"version", m->info().version},
                                {"direction", direction_text(m->info().direction)},
                                {"citation", m->info().citation},
                                {"file", registry.source_of(m->info().id)}});
    out["folders"] = PluginRegistry::default_locations(program_folder());
    print(out.dump(2) + "\n");
    return 0;
  }
  std::vector<std::vector<std::string>> rows = {{"kind", "id", "version", "name", "citation"}};
  for (const auto& f : registry.filters())
    rows.push_back({"filter", f->info().id, f->info().version, f->info().name, f->info().citation});
  for (const auto& m : registry.metrics())
    rows.push_back({"metric", m->info().id, m->info().version, m->info().name, m->info().citation});
  print(format_table(rows));
  std::string folders = "\nPlugin folders searched, in order:\n";
  for (const auto& dir : PluginRegistry::default_locations(program_folder()))
    folders += "  " + dir + (std::filesystem::is_directory(dir) ? "" : "  (absent)") + "\n";
  print(folders);
  return 0;
}

int run_help(PluginRegistry& registry, const Arguments& args) {
  const std::string& id = args.positionals[0];
  const PluginInfo* info = nullptr;
  ParamList specs;
  const MetricInfo* metric_info = nullptr;
  if (auto f = registry.find_filter(id)) {
    info = &f->info();
    specs = f->parameters();
  } else if (auto m = registry.find_metric(id)) {
    info = metric_info = &m->info();
    specs = m->parameters();
  } else {
    warn_load_problems(registry);
    throw Error("no plugin named '" + id + "' (meshqa list shows the available plugins)");
  }
  if (args.flag("json")) {
    ordered_json out{
        {"id", info->id},
        {"name", info->name},
        {"version", info->version},
        {"kind", metric_info ? "metric" : "filter"},
        {"role", metric_info ? "metric" : role_name(info->role)},
        {"description", info->description},
        {"citation", info->citation},
        {"cost", {{"seconds_per_million_vertices", info->cost}, {"seconds_per_call", info->cost_per_call}}},
        {"memory_per_vertex", info->memory},
        {"parameters", params_json(specs)}};
    print(out.dump(2) + "\n");
    return 0;
  }
  std::string text = info->name + " (" + info->id + " " + info->version + ", " + (metric_info ? "metric" : "filter") +
                     ")\n  " + info->description + "\n\nCitation:\n  " + info->citation + "\n";
  if (!info->requirements.empty()) {
    text += "\nRequires:\n";
    for (Requirement r : info->requirements) text += std::string("  ") + requirement_text(r) + "\n";
  }
  if (!metric_info && !info->strength.empty())
    text += std::string("\nRole: ") + role_name(info->role) + ", strength --" + info->strength + "\n";
  if (metric_info)
    text += std::string("\nScore: ") + direction_text(metric_info->direction) + ", identical meshes give " +
            format_number(metric_info->best) + (metric_info->unit.empty() ? "" : " " + metric_info->unit) + "\n";
  text += "\nCost (for balancing sweeps): about " + format_number(info->cost) + " s per million vertices" +
          (metric_info ? " of both meshes" : "") +
          (info->cost_per_call > 0 ? " + " + format_number(info->cost_per_call) + " s per call" : std::string()) + "\n";
  text += "\nParameters:\n" + parameter_table(specs);
  if (!info->help.empty()) text += "\n" + info->help + "\n";
  print(text);
  return 0;
}

namespace {

ordered_json repairs_json(const LoadReport& report) {
  ordered_json out = ordered_json::object();
  for (const Repair& r : report.repairs) out[r.kind] = r.count;
  if (report.point_set) out["point_set"] = true;
  return out;
}

}  // namespace

namespace {

void warn_about_load(const std::string& file, const LoadReport& report) {
  if (!report.summary().empty())
    std::fprintf(stderr, "meshqa: warning: %s: %s\n", file.c_str(), report.summary().c_str());
}

}  // namespace

Mesh load_mesh(const Arguments& args, const std::string& file, ReadOptions options, LoadReport* report) {
  LoadReport local;
  options.strict = args.flag("strict");
  options.report = report ? report : &local;
  Mesh mesh = read_mesh(file, options);
  warn_about_load(file, *options.report);
  return mesh;
}

int run_info(const Arguments& args) {
  ReadOptions options;
  options.require_triangles = false;
  LoadReport report;
  const Mesh mesh = load_mesh(args, args.positionals[0], options, &report);
  const MeshInfo i = inspect(mesh);
  if (args.flag("json")) {
    ordered_json out{{"file", args.positionals[0]},
                     {"vertices", i.vertices},
                     {"faces", i.faces},
                     {"edges", i.edges},
                     {"bbox_min", i.bbox_min},
                     {"bbox_max", i.bbox_max},
                     {"bbox_diagonal", i.bbox_diagonal},
                     {"max_dimension", i.max_dimension},
                     {"triangles_only", i.triangles_only},
                     {"manifold", i.manifold()},
                     {"non_manifold_vertices", i.non_manifold_vertices},
                     {"closed", i.closed},
                     {"boundary_loops", i.boundary_loops},
                     {"boundary_edges", i.boundary_edges},
                     {"components", i.components},
                     {"isolated_vertices", i.isolated_vertices},
                     {"degenerate_faces", i.degenerate_faces},
                     {"repairs", repairs_json(report)}};
    print(out.dump(2) + "\n");
    return 0;
  }
  auto n = [](std::size_t v) { return std::to_string(v); };
  auto xyz = [](const std::array<double, 3>& p) {
    return format_number(p[0]) + " " + format_number(p[1]) + " " + format_number(p[2]);
  };
  print(format_table({{"file", args.positionals[0]},
                      {"vertices", n(i.vertices)},
                      {"faces", n(i.faces) + (i.faces == 0       ? " (a point set)"
                                              : i.triangles_only ? " (triangles)"
                                                                 : " (not all triangles)")},
                      {"edges", n(i.edges)},
                      {"bbox min", xyz(i.bbox_min)},
                      {"bbox max", xyz(i.bbox_max)},
                      {"bbox diagonal", format_number(i.bbox_diagonal)},
                      {"manifold", i.manifold() ? "yes" : "no (" + n(i.non_manifold_vertices) + " vertices)"},
                      {"closed", i.closed ? "yes" : "no"},
                      {"boundary loops", n(i.boundary_loops) + " (" + n(i.boundary_edges) + " edges)"},
                      {"components", n(i.components)},
                      {"isolated vertices", n(i.isolated_vertices)},
                      {"degenerate faces", n(i.degenerate_faces)},
                      {"on load", report.summary().empty() ? "read as it is" : report.summary()}}));
  return 0;
}

int run_filter(PluginRegistry& registry, const Arguments& args) {
  const auto output = args.value("out");
  if (!output) throw UsageError("meshqa filter: no output file: give -o OUT (see meshqa filter --help)");
  auto filter = filter_or_throw(registry, args.positionals[0]);
  format_for_writing(*output);  // refuse an unknown extension before the work, not after
  const Mesh input = load_mesh(args, args.positionals[1]);
  ParamValues params = resolve_parameters(filter->parameters(), &input, args.parameters);
  Job job(args);
  Progress stage(job.progress(), filter->info().name);
  Mesh result = run_filter(*filter, input, params, stage, args.positionals[1]);
  job.done();
  meshqa::write_mesh(result, std::filesystem::path(*output));
  return 0;
}

namespace {

struct MeshPair {
  Mesh reference;
  Mesh distorted;
  LoadReport repairs[2];
};

// Both files load at once: on a 26k-vertex pair reading and checking them is a
// fifth of an MSDM2 run. The reference's error, if any, is the one reported.
MeshPair read_pair(const Arguments& args, std::size_t first) {
  std::optional<Mesh> meshes[2];
  LoadReport reports[2];
  std::exception_ptr errors[2];
  ReadOptions options;
  options.strict = args.flag("strict");
  tbb::parallel_for(0, 2, [&](int i) {
    try {
      ReadOptions mine = options;
      mine.report = &reports[i];
      meshes[i].emplace(read_mesh(args.positionals[first + static_cast<std::size_t>(i)], mine));
    } catch (...) {
      errors[i] = std::current_exception();
    }
  });
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
  for (std::size_t i = 0; i < 2; ++i)  // after both loaded, so that the warnings come in order
    warn_about_load(args.positionals[first + i], reports[i]);
  return {std::move(*meshes[0]), std::move(*meshes[1]), {std::move(reports[0]), std::move(reports[1])}};
}

std::string describe_scalars(const MetricResult& r) {
  std::vector<std::vector<std::string>> rows = {{"scalar", "value", "unit"}};
  for (const auto& s : r.scalars) rows.push_back({s.name, format_number(s.value), s.unit});
  return format_table(rows);
}

}  // namespace

int run_metric(PluginRegistry& registry, const Arguments& args) {
  if (args.flag("json") && args.flag("csv")) throw UsageError("meshqa metric: --json and --csv exclude each other");
  auto metric = metric_or_throw(registry, args.positionals[0]);
  std::optional<MapOutput> map_output;
  if (const auto file = args.value("map")) map_output = map_output_from(args, *file);  // checked before the work
  const MeshPair meshes = read_pair(args, 1);
  ParamValues params = resolve_parameters(metric->parameters(), &meshes.reference, args.parameters);
  Job job(args);
  Progress stage(job.progress(), metric->info().name);
  MetricResult result = run_metric(*metric, meshes.reference, meshes.distorted, params, stage,
                                   {args.positionals[1], args.positionals[2]});
  job.done();
  if (map_output) {
    for (const std::string& line : save_maps(result, meshes.reference, meshes.distorted, *map_output))
      if (!args.quiet()) std::fprintf(stderr, "meshqa: %s\n", line.c_str());
  }
  const bool repaired = !meshes.repairs[0].summary().empty() || !meshes.repairs[1].summary().empty();
  if (args.flag("json") && repaired) {
    ordered_json out = ordered_json::parse(to_json(result, args.flag("with-maps")));
    out["repairs"] = {{"reference", repairs_json(meshes.repairs[0])}, {"distorted", repairs_json(meshes.repairs[1])}};
    print(out.dump(2) + "\n");
  } else if (args.flag("json"))
    print(to_json(result, args.flag("with-maps")) + "\n");
  else if (args.flag("csv"))
    print(to_csv(result));
  else {
    print(metric->info().name + " = " + format_number(result.headline().value) +
          (result.headline().unit.empty() ? "" : " " + result.headline().unit) + "  (" +
          direction_text(metric->info().direction) + ", " + format_number(result.seconds) + " s)\n\n");
    print(describe_scalars(result));
    for (const auto& note : result.notes) print("note: " + note + "\n");
  }
  return 0;
}

int run_compare(PluginRegistry& registry, const Arguments& args) {
  if (args.flag("json") && args.flag("csv")) throw UsageError("meshqa compare: --json and --csv exclude each other");
  if (!args.parameters.empty())
    throw UsageError("meshqa compare: runs every metric with its defaults; use meshqa metric to set parameters");
  warn_load_problems(registry);
  const MeshPair meshes = read_pair(args, 0);
  Job job(args);
  const std::vector<MetricRequest> requests = every_metric(registry);
  const std::vector<Evaluation> evaluations = evaluate(meshes.reference, meshes.distorted, requests, job.progress(), {},
                                                       {args.positionals[0], args.positionals[1]});
  job.done();
  if (job.progress().cancel_requested()) throw Cancelled();
  std::vector<std::vector<std::string>> rows = {{"metric", "value", "unit", "direction", "time (s)", "status"}};
  ordered_json all = ordered_json::array();
  std::string csv = "metric,scalar,value,unit\n";
  bool failed = false;
  for (std::size_t i = 0; i < evaluations.size(); ++i) {
    const Evaluation& e = evaluations[i];
    const MetricInfo& info = requests[i].metric->info();
    if (e.status == EvaluationStatus::Done) {
      const MetricResult& r = *e.result;
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%.3f", r.seconds);
      rows.push_back({info.id, format_number(r.headline().value), r.headline().unit, direction_text(info.direction),
                      seconds, status_name(e.status)});
      all.push_back(ordered_json::parse(to_json(r, args.flag("with-maps"), -1)));
      all.back()["status"] = status_name(e.status);
      csv += to_csv(r, false);
      continue;
    }
    failed = failed || e.status == EvaluationStatus::Failed;
    rows.push_back({info.id, "-", info.unit, direction_text(info.direction), "-",
                    std::string(status_name(e.status)) + ": " + e.reason});
    all.push_back({{"metric", info.id}, {"status", status_name(e.status)}, {"value", nullptr}, {"reason", e.reason}});
  }
  if (args.flag("json"))
    print(all.dump(2) + "\n");
  else if (args.flag("csv"))
    print(csv);
  else
    print(format_table(rows));
  if (failed) std::fprintf(stderr, "meshqa: error: some metrics failed (see the table)\n");
  return failed ? 1 : 0;
}

}  // namespace meshqa::cli
