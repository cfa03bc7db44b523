// SPDX-License-Identifier: GPL-3.0-or-later
#include "meshqa/sweep.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "meshqa/content_hash.h"
#include "meshqa/error.h"
#include "meshqa/evaluation.h"
#include "meshqa/io.h"
#include "meshqa/mesh.h"
#include "meshqa/progress.h"
#include "meshqa/registry.h"

namespace meshqa {
namespace fs = std::filesystem;

SweepCounts& SweepCounts::operator+=(const SweepCounts& o) {
  done += o.done;
  cached += o.cached;
  failed += o.failed;
  not_applicable += o.not_applicable;
  cancelled += o.cancelled;
  return *this;
}

std::string summary_text(const SweepCounts& c) {
  return std::to_string(c.done) + " done, " + std::to_string(c.cached) + " cached, " + std::to_string(c.failed) +
         " failed, " + std::to_string(c.not_applicable) + " not applicable" +
         (c.cancelled ? ", " + std::to_string(c.cancelled) + " cancelled" : "");
}

struct ModelCache::Impl {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const Mesh>> meshes;
};

ModelCache::ModelCache() : impl_(std::make_unique<Impl>()) {}
ModelCache::~ModelCache() = default;

std::shared_ptr<const Mesh> ModelCache::get(const std::string& file) {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    auto it = impl_->meshes.find(file);
    if (it != impl_->meshes.end()) return it->second;
  }
  auto mesh = std::make_shared<const Mesh>(read_mesh(file));  // outside the lock: loads run side by side
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->meshes.emplace(file, std::move(mesh)).first->second;
}

namespace {

using nlohmann::json;  // std::map objects: keys sorted, so the key text is canonical

json value_json(const ParamValue& v) {
  return std::visit([](const auto& x) { return json(x); }, v);
}

// Every declared parameter: the given value, else the declared default; a default
// that depends on the mesh is named, since the mesh's content is in the key.
json parameters_json(const ParamList& specs, const std::map<std::string, ParamValue>& given) {
  json out = json::object();
  for (const ParamSpec& spec : specs) {
    auto it = given.find(spec.name);
    if (it != given.end())
      out[spec.name] = value_json(it->second);
    else if (spec.default_for_mesh)
      out[spec.name] = "default for the mesh: " + spec.default_description;
    else
      out[spec.name] = value_json(spec.default_value);
  }
  return out;
}

std::string file_safe(const std::string& text) {
  std::string out;
  for (char c : text) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? c : '_';
  return out;
}

struct MetricKey {
  const MetricSpec* spec = nullptr;
  std::shared_ptr<const Metric> metric;
  std::string text;  // canonical JSON of what the result depends on
  std::string hash;
};

MetricKey metric_key(const SweepJob& job, const MetricSpec& spec, const PluginRegistry& registry) {
  MetricKey k;
  k.spec = &spec;
  k.metric = registry.find_metric(spec.metric);
  if (!k.metric) throw Error("no metric named '" + spec.metric + "'");
  const json key{{"kind", "metric-result"},
                 {"meshqa", MESHQA_VERSION},
                 {"reference", job.reference_hash},
                 {"distorted", job.distorted_key},
                 {"metric", spec.metric},
                 {"metric_version", k.metric->info().version},
                 {"parameters", parameters_json(k.metric->parameters(), spec.parameters)}};
  k.text = key.dump();
  k.hash = text_sha256(k.text);
  return k;
}

// The fields every row of a (job, metric) shares.
ResultRow base_row(const SweepJob& job, const MetricKey& key) {
  ResultRow row;
  row.model = job.model;
  if (job.pair) {
    row.distortion = job.pair->name;
    row.group = job.pair->group;
    row.mos = job.pair->mos;
  } else {
    row.distortion = job.distortion->label;
    row.filter = job.distortion->filter;
    for (const auto& [name, value] : job.parameters) row.parameters[name] = format_value(value);
  }
  row.metric = key.spec->label;
  row.metric_id = key.spec->metric;
  row.key = key.hash;
  return row;
}

// A done result gives one row per scalar, the headline first; anything else one
// row without a value.
std::vector<ResultRow> rows_of(const ResultRow& base, const std::string& status, const std::string& reason,
                               const std::vector<Scalar>& scalars, double seconds) {
  std::vector<ResultRow> rows;
  if (status != "done" || scalars.empty()) {
    ResultRow row = base;
    row.status = status;
    row.reason = reason;
    rows.push_back(std::move(row));
    return rows;
  }
  for (std::size_t i = 0; i < scalars.size(); ++i) {
    ResultRow row = base;
    row.quantity = scalars[i].name;
    row.headline = i == 0;
    row.value = scalars[i].value;
    row.unit = scalars[i].unit;
    row.seconds = seconds;
    rows.push_back(std::move(row));
  }
  return rows;
}

json number_json(double v) { return std::isfinite(v) ? json(v) : json(format_number(v)); }
double number_from(const json& j) { return j.is_string() ? parse_number(j.get<std::string>()) : j.get<double>(); }

// The cache of one sweep folder: distorted meshes and results, each a file named
// by its key, holding the key's text so that a reuse can be checked.
class SweepCache {
 public:
  explicit SweepCache(const SweepOptions& options)
      : meshes_(root(options) / "meshes"), results_(root(options) / "results"), options_(options) {}

  static fs::path root(const SweepOptions& options) {
    return options.cache_dir.empty() ? fs::path(options.out_dir) / "cache" : fs::path(options.cache_dir);
  }

  struct Entry {
    std::string status, reason;
    double seconds = 0;
    std::vector<Scalar> scalars;
    std::vector<std::string> map_domains;  // the domains the result had maps on
  };

  std::optional<Entry> result(const MetricKey& key) const {
    const fs::path file = results_ / (key.hash + ".json");
    std::error_code ec;
    if (!fs::exists(file, ec)) return std::nullopt;
    try {
      std::ifstream in(file, std::ios::binary);
      const json j = json::parse(in);
      if (j.at("key").dump() != key.text) throw Error("written for other inputs");
      Entry e;
      e.status = j.at("status").get<std::string>();
      e.reason = j.value("reason", "");
      e.seconds = j.value("seconds", 0.0);
      for (const auto& s : j.at("scalars"))
        e.scalars.push_back({s.at("name").get<std::string>(), number_from(s.at("value")), s.value("unit", ""),
                             s.value("description", "")});
      for (const auto& d : j.value("map_domains", json::array())) e.map_domains.push_back(d.get<std::string>());
      if (e.status != "done" && e.status != "not-applicable") throw Error("holds a " + e.status + " result");
      return e;
    } catch (const std::exception& ex) {
      warn(file.string() + ": corrupt cache entry (" + ex.what() + "); recomputing");
      return std::nullopt;
    }
  }

  // Failed and cancelled evaluations are not kept: a rerun retries them.
  void store(const MetricKey& key, const Evaluation& e) const {
    if (e.status != EvaluationStatus::Done && e.status != EvaluationStatus::NotApplicable) return;
    json j{{"key", json::parse(key.text)}, {"status", status_name(e.status)}, {"reason", e.reason}};
    j["scalars"] = json::array();
    j["map_domains"] = json::array();
    if (e.result) {
      j["seconds"] = e.result->seconds;
      for (const Scalar& s : e.result->scalars)
        j["scalars"].push_back(
            {{"name", s.name}, {"value", number_json(s.value)}, {"unit", s.unit}, {"description", s.description}});
      for (const VertexMap& m : e.result->maps) {
        const std::string domain = domain_name(m.domain);
        if (std::find(j["map_domains"].begin(), j["map_domains"].end(), domain) == j["map_domains"].end())
          j["map_domains"].push_back(domain);
      }
    }
    write(results_ / (key.hash + ".json"), j.dump(1) + "\n");
  }

  std::optional<Mesh> mesh(const SweepJob& job) const {
    const fs::path file = meshes_ / (job.distorted_key + ".ply");
    std::error_code ec;
    if (!fs::exists(file, ec)) return std::nullopt;
    try {
      return read_mesh(file);
    } catch (const std::exception& ex) {
      warn(std::string(ex.what()) + ": corrupt cached mesh; recomputing");
      return std::nullopt;
    }
  }

  void store_mesh(const SweepJob& job, const Mesh& mesh) const {
    fs::create_directories(meshes_);
    write(meshes_ / (job.distorted_key + ".key.json"), job.distorted_key_text + "\n");
    write_mesh(mesh, meshes_ / (job.distorted_key + ".ply"));
  }

 private:
  void write(const fs::path& file, const std::string& text) const {
    fs::create_directories(file.parent_path());
    write_file_atomically(file, text);
  }
  void warn(const std::string& line) const {
    if (options_.warn) options_.warn(line);
  }

  fs::path meshes_, results_;
  const SweepOptions& options_;
};

std::string map_file(const SweepOptions& options, const SweepJob& job, const MetricKey& key,
                     const std::string& domain) {
  std::string name = job.pair ? job.pair->name : job.distortion->label;
  for (const auto& [param, value] : job.parameters) name += "-" + param + "_" + format_value(value);
  name += "-" + key.spec->label + "-" + key.hash.substr(0, 8) + (domain == "reference" ? "-on-reference" : "");
  return (fs::path(options.maps_dir) / file_safe(job.model) / (file_safe(name) + ".ply")).string();
}

// Every map of a result, as properties of the mesh it belongs to (one file per mesh).
void save_maps(const SweepOptions& options, const SweepJob& job, const MetricKey& key, const MetricResult& result,
               const Mesh& reference, const Mesh& distorted) {
  for (MapDomain domain : {MapDomain::Distorted, MapDomain::Reference}) {
    WriteOptions w;
    w.format = MeshFormat::PlyBinary;
    for (const VertexMap& m : result.maps)
      if (m.domain == domain) w.properties.push_back({m.name, &m.values});
    if (w.properties.empty()) continue;
    const fs::path file = map_file(options, job, key, domain_name(domain));
    fs::create_directories(file.parent_path());
    write_mesh(domain == MapDomain::Reference ? reference : distorted, file, w);
  }
}

bool maps_present(const SweepOptions& options, const SweepJob& job, const MetricKey& key,
                  const std::vector<std::string>& domains) {
  if (options.maps_dir.empty()) return true;
  std::error_code ec;
  for (const auto& d : domains)
    if (!fs::exists(map_file(options, job, key, d), ec)) return false;
  return true;
}

// Memory of a process holding two meshes, for the estimate before a metric runs:
// Surface_mesh and the file's soup while it loads, measured with `meshqa metric rms`
// on a 104k-vertex pair (61 MB peak).
constexpr double kMeshBytesPerVertex = 300;
constexpr double kProcessBytes = 32e6;

// "182 MB", "32.19 MB": to 10 kB below 100 MB.
std::string megabytes(double bytes) {
  const double mb = bytes / 1e6;
  return format_number(mb < 100 ? std::round(mb * 100) / 100 : std::round(mb)) + " MB";
}

class JobRunner {
 public:
  JobRunner(const SweepPlan& plan, const SweepJob& job, const PluginRegistry& registry, const SweepOptions& options,
            ModelCache& models, Progress& progress)
      : plan_(plan),
        job_(job),
        registry_(registry),
        options_(options),
        models_(models),
        progress_(progress),
        cache_(options) {}

  JobOutcome run() {
    std::vector<MetricKey> pending;
    for (const MetricSpec& spec : plan_.spec->metrics) {
      MetricKey key = metric_key(job_, spec, registry_);
      const auto cached = cache_.result(key);
      if (cached && maps_present(options_, job_, key, cached->map_domains)) {
        add(base_row(job_, key), cached->status, cached->reason, cached->scalars, cached->seconds, true);
      } else {
        pending.push_back(std::move(key));
      }
    }
    if (options_.max_memory > 0) pending = within_memory(std::move(pending));
    if (!pending.empty() && !progress_.cancel_requested()) {
      if (options_.run_elsewhere)
        compute_elsewhere(pending);
      else
        compute(pending);
    }
    return std::move(outcome_);
  }

 private:
  void compute(const std::vector<MetricKey>& pending) {
    std::shared_ptr<const Mesh> reference;
    std::optional<Mesh> distorted;
    try {
      reference = models_.get(job_.reference_file);
      distorted = distorted_mesh(*reference);
    } catch (const Cancelled&) {
      return;
    } catch (const std::exception& e) {
      for (const MetricKey& key : pending) add(base_row(job_, key), "failed", e.what(), {}, 0, false);
      return;
    }
    std::vector<MetricRequest> requests;
    requests.reserve(pending.size());
    for (const MetricKey& key : pending) requests.push_back({key.metric, key.spec->parameters});
    Progress quiet;  // the sweep reports whole results; a job's own progress would interleave
    quiet.link_cancel(progress_);
    EvaluationObserver observer;
    observer.finished = [&](std::size_t i, const Evaluation& e) {
      if (e.status == EvaluationStatus::Cancelled) return;  // not a result: a rerun does it
      cache_.store(pending[i], e);
      if (e.result && !options_.maps_dir.empty())
        save_maps(options_, job_, pending[i], *e.result, *reference, *distorted);
      add(base_row(job_, pending[i]), status_name(e.status), e.reason,
          e.result ? e.result->scalars : std::vector<Scalar>{}, e.result ? e.result->seconds : 0, false);
    };
    evaluate(*reference, *distorted, requests, quiet, observer, labels());
  }

  // The metrics whose estimated memory fits options.max_memory; the others fail,
  // with the estimate.
  std::vector<MetricKey> within_memory(std::vector<MetricKey> pending) {
    std::vector<MetricKey> fitting;
    for (MetricKey& key : pending) {
      const double declared = key.metric->info().memory;
      const double estimate = kProcessBytes + (kMeshBytesPerVertex + declared) * job_.vertices;
      if (estimate <= static_cast<double>(options_.max_memory)) {
        fitting.push_back(std::move(key));
        continue;
      }
      add(base_row(job_, key), "failed",
          "not run: it would need about " + megabytes(estimate) + " (" + format_number(declared) +
              " bytes per vertex as its plugin declares, on " + format_number(job_.vertices) +
              " vertices, plus the meshes), over --max-memory " + megabytes(static_cast<double>(options_.max_memory)),
          {}, 0, false);
    }
    return fitting;
  }

  // The other process's rows for the pending keys; where it gave none, what it cached
  // before it ended, and failed rows with its fate for the rest.
  void compute_elsewhere(const std::vector<MetricKey>& pending) {
    std::vector<std::string> labels;
    labels.reserve(pending.size());
    for (const MetricKey& key : pending) labels.push_back(key.spec->label);
    const ElsewhereOutcome other = options_.run_elsewhere(job_, labels);
    std::vector<MetricKey> left;
    for (const MetricKey& key : pending)
      if (!take_elsewhere_result(key, other)) left.push_back(key);
    for (const MetricKey& key : left) {
      const ElsewhereOutcome alone =
          left.size() == 1 || progress_.cancel_requested() ? other : options_.run_elsewhere(job_, {key.spec->label});
      if (!take_elsewhere_result(key, alone))
        add(base_row(job_, key), "failed",
            alone.ran ? "the job's process gave no result for it" : "the job's process " + alone.reason, {}, 0, false);
    }
  }

  // The key's rows from the other process, or what it cached before it ended.
  bool take_elsewhere_result(const MetricKey& key, const ElsewhereOutcome& other) {
    std::vector<ResultRow> rows;
    for (const ResultRow& r : other.rows)
      if (r.key == key.hash) rows.push_back(r);
    if (!rows.empty()) {
      add_rows(std::move(rows));
      return true;
    }
    const auto cached = cache_.result(key);
    if (!cached) return false;
    add(base_row(job_, key), cached->status, cached->reason, cached->scalars, cached->seconds, false);
    return true;
  }

  // Rows made elsewhere, counted and logged as if made here.
  void add_rows(std::vector<ResultRow> rows) {
    const ResultRow& r = rows.front();
    std::vector<Scalar> scalars;
    for (const ResultRow& row : rows)
      if (row.has_value()) scalars.push_back({row.quantity, row.value, row.unit, {}});
    ResultRow base = r;
    base.quantity.clear();
    base.value = std::nan("");
    base.headline = true;
    add(base, r.status, r.reason, scalars, r.seconds, false);
  }

  // The reference's file, and the distorted file or what made the distorted mesh.
  PairLabels labels() const {
    if (job_.pair) return {job_.reference_file, job_.pair->distorted};
    return {job_.reference_file, job_.distortion->label + " of " + job_.reference_file};
  }

  Mesh distorted_mesh(const Mesh& reference) {
    if (job_.pair) return read_mesh(job_.pair->distorted);
    if (auto cached = cache_.mesh(job_)) return std::move(*cached);
    const auto filter = registry_.find_filter(job_.distortion->filter);
    if (!filter) throw Error("no filter named '" + job_.distortion->filter + "'");
    Progress quiet;
    quiet.link_cancel(progress_);
    try {
      Mesh out = run_filter(*filter, reference, resolve_parameters(filter->parameters(), &reference, job_.parameters),
                            quiet, job_.reference_file);
      cache_.store_mesh(job_, out);
      return out;
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& e) {
      throw Error(std::string("distortion failed: ") + e.what());
    }
  }

  void add(const ResultRow& base, const std::string& status, const std::string& reason,
           const std::vector<Scalar>& scalars, double seconds, bool cached) {
    std::vector<ResultRow> rows = rows_of(base, status, reason, scalars, seconds);
    if (cached)
      ++outcome_.counts.cached;
    else if (status == "done")
      ++outcome_.counts.done;
    else if (status == "failed")
      ++outcome_.counts.failed;
    else if (status == "not-applicable")
      ++outcome_.counts.not_applicable;
    else
      ++outcome_.counts.cancelled;
    if (options_.log) {
      const ResultRow& r = rows.front();
      std::string line = r.model + " " + r.distortion + (r.parameters.empty() ? "" : " " + r.parameter_text()) + " " +
                         r.metric + ": " + (r.has_value() ? format_number(r.value) : r.status + " (" + r.reason + ")");
      options_.log(line + (cached ? " (cached)" : ""));
    }
    outcome_.rows.insert(outcome_.rows.end(), rows.begin(), rows.end());
  }

  const SweepPlan& plan_;
  const SweepJob& job_;
  const PluginRegistry& registry_;
  const SweepOptions& options_;
  ModelCache& models_;
  Progress& progress_;
  SweepCache cache_;
  JobOutcome outcome_;
};

// Every combination of the grid's values, in the order of the parameter names.
std::vector<std::map<std::string, ParamValue>> grid_points(const ParamGrid& grid) {
  std::vector<std::map<std::string, ParamValue>> out = {{}};
  for (const auto& [name, values] : grid) {
    std::vector<std::map<std::string, ParamValue>> next;
    for (const auto& partial : out)
      for (const auto& v : values) {
        auto point = partial;
        point[name] = v;
        next.push_back(std::move(point));
      }
    out.swap(next);
  }
  return out;
}

// Seconds a job spends outside the plugins (reading, hashing, writing the cache),
// per million vertices and per job: a rough allowance, small beside the metrics.
constexpr double kJobCostPerMillion = 1.0;
constexpr double kJobCostPerCall = 0.01;

// The declared cost of the spec's metrics on a pair of `vertices` vertices in all.
double metrics_cost(const ExperimentSpec& spec, const PluginRegistry& registry, double vertices) {
  const double millions = vertices * 1e-6;
  double cost = kJobCostPerCall + kJobCostPerMillion * millions;
  for (const MetricSpec& m : spec.metrics)
    if (const auto metric = registry.find_metric(m.metric))
      cost += metric->info().cost_per_call + metric->info().cost * millions;
  return cost;
}

void add_distortion_jobs(const ExperimentSpec& spec, const PluginRegistry& registry,
                         const std::map<std::string, std::string>& hashes, SweepPlan& plan) {
  for (const ModelSpec& model : spec.models)
    for (const DistortionSpec& dist : spec.distortions) {
      ParamGrid grid = dist.grid;
      if (auto it = dist.grid_per_model.find(model.name); it != dist.grid_per_model.end())
        for (const auto& [name, values] : it->second) grid[name] = values;
      const auto filter = registry.find_filter(dist.filter);
      if (!filter) throw Error("no filter named '" + dist.filter + "'");
      for (auto& point : grid_points(grid)) {
        SweepJob job;
        job.index = plan.jobs.size();
        job.model = model.name;
        job.reference_file = model.file;
        job.reference_hash = hashes.at(model.file);
        job.distortion = &dist;
        job.parameters = std::move(point);
        const json key{{"kind", "distorted-mesh"},
                       {"meshqa", MESHQA_VERSION},
                       {"reference", job.reference_hash},
                       {"filter", dist.filter},
                       {"filter_version", filter->info().version},
                       {"parameters", parameters_json(filter->parameters(), job.parameters)}};
        job.distorted_key_text = key.dump();
        job.distorted_key = text_sha256(job.distorted_key_text);
        // The distorted mesh is taken to be as large as the model: exact for every
        // filter that moves vertices, a guess for remeshing ones.
        const auto vertices = static_cast<double>(estimated_vertex_count(model.file));
        job.vertices = 2 * vertices;
        job.cost = filter->info().cost_per_call + filter->info().cost * vertices * 1e-6 +
                   metrics_cost(spec, registry, 2 * vertices);
        plan.jobs.push_back(std::move(job));
      }
    }
}

}  // namespace

SweepPlan plan_sweep(const ExperimentSpec& spec, const PluginRegistry& registry) {
  SweepPlan plan;
  plan.spec = &spec;
  std::map<std::string, std::string> hashes;  // file → SHA-256 of its bytes
  auto hash = [&hashes](const std::string& file) -> const std::string& {
    auto it = hashes.find(file);
    if (it == hashes.end()) it = hashes.emplace(file, file_sha256(file)).first;
    return it->second;
  };
  for (const ModelSpec& m : spec.models) hash(m.file);
  add_distortion_jobs(spec, registry, hashes, plan);
  for (const PairSpec& pair : spec.pairs) {
    SweepJob job;
    job.index = plan.jobs.size();
    job.model = fs::path(pair.reference).stem().string();
    job.reference_file = pair.reference;
    job.reference_hash = hash(pair.reference);
    job.pair = &pair;
    job.distorted_hash = hash(pair.distorted);
    job.distorted_key = job.distorted_hash;
    job.distorted_key_text = json{{"kind", "file"}, {"sha256", job.distorted_hash}}.dump();
    job.vertices = static_cast<double>(estimated_vertex_count(pair.reference) + estimated_vertex_count(pair.distorted));
    job.cost = metrics_cost(spec, registry, job.vertices);
    plan.jobs.push_back(std::move(job));
  }
  return plan;
}

std::vector<const SweepJob*> jobs_by_cost(const SweepPlan& plan) {
  std::vector<const SweepJob*> order;
  for (const SweepJob& job : plan.jobs) order.push_back(&job);
  std::stable_sort(order.begin(), order.end(), [](const SweepJob* a, const SweepJob* b) { return a->cost > b->cost; });
  return order;
}

std::vector<const SweepJob*> shard_jobs(const SweepPlan& plan, std::size_t index, std::size_t count) {
  if (count == 0 || index >= count) throw Error("a shard must be one of 1.." + std::to_string(count));
  std::vector<double> load(count, 0.0);
  std::vector<const SweepJob*> mine;
  for (const SweepJob* job : jobs_by_cost(plan)) {
    const std::size_t least = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    load[least] += job->cost;
    if (least == index) mine.push_back(job);
  }
  std::sort(mine.begin(), mine.end(), [](const SweepJob* a, const SweepJob* b) { return a->index < b->index; });
  return mine;
}

std::vector<ResultRow> missing_rows(const SweepPlan& plan, const SweepJob& job, const PluginRegistry& registry,
                                    const std::string& reason) {
  std::vector<ResultRow> rows;
  for (const MetricSpec& spec : plan.spec->metrics) {
    ResultRow row = base_row(job, metric_key(job, spec, registry));
    row.status = "failed";
    row.reason = reason;
    rows.push_back(std::move(row));
  }
  return rows;
}

JobOutcome run_job(const SweepPlan& plan, const SweepJob& job, const PluginRegistry& registry,
                   const SweepOptions& options, ModelCache& models, Progress& progress) {
  return JobRunner(plan, job, registry, options, models, progress).run();
}

void write_tables(const std::vector<ResultRow>& rows, const std::string& out_dir) {
  fs::create_directories(out_dir);
  write_file_atomically(fs::path(out_dir) / "results.csv", to_csv(rows));
  write_file_atomically(fs::path(out_dir) / "results.json", to_json(rows));
  write_file_atomically(fs::path(out_dir) / "results-wide.csv", to_wide_csv(rows));
  write_file_atomically(fs::path(out_dir) / "tables.md", to_markdown(rows));
}

SweepResult run_sweep(const SweepPlan& plan, const std::vector<const SweepJob*>& jobs, const PluginRegistry& registry,
                      const SweepOptions& options, Progress& progress) {
  fs::create_directories(options.out_dir);
  const std::size_t total = jobs.size() * plan.spec->metrics.size();
  std::atomic<std::size_t> finished{0};
  std::mutex log_mutex;
  SweepOptions numbered = options;  // the log lines get "[k/N]"
  numbered.log = [&](const std::string& line) {
    const std::size_t k = ++finished;
    progress.report(static_cast<double>(k) / static_cast<double>(std::max<std::size_t>(total, 1)));
    if (!options.log) return;
    std::lock_guard<std::mutex> lock(log_mutex);
    options.log("[" + std::to_string(k) + "/" + std::to_string(total) + "] " + line);
  };
  if (options.warn)
    numbered.warn = [&](const std::string& line) {
      std::lock_guard<std::mutex> lock(log_mutex);
      options.warn(line);
    };
  ModelCache models;
  std::vector<JobOutcome> outcomes(jobs.size());
  // Jobs run side by side; each metric inside also runs in parallel, and TBB shares
  // the cores between both levels.
  if (options.run_elsewhere) {
    // Each job's process uses every core itself.
    for (std::size_t i = 0; i < jobs.size() && !progress.cancel_requested(); ++i)
      outcomes[i] = run_job(plan, *jobs[i], registry, numbered, models, progress);
  } else {
    tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t i) {
      outcomes[i] = run_job(plan, *jobs[i], registry, numbered, models, progress);
    });
  }
  SweepResult result;
  for (auto& o : outcomes) {
    result.rows.insert(result.rows.end(), o.rows.begin(), o.rows.end());
    result.counts += o.counts;
  }
  result.cancelled = progress.cancel_requested();
  write_tables(result.rows, options.out_dir);
  return result;
}

}  // namespace meshqa
