// SPDX-License-Identifier: GPL-3.0-or-later
// Running an experiment: every distorted mesh (a model × a point of a distortion's
// grid, or a given pair) is one job, scored by every metric of the spec. Results
// are cached under content keys: the SHA-256 of the input files' bytes, the plugin
// id and version, every parameter value and the meshqa version. A cached value is
// reused only when all of them match; labels are only names. Failures are never
// cached, so a rerun retries them. The CLI's `sweep`, the Python module and the
// cluster runners all go through this.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "meshqa/experiment.h"
#include "meshqa/export.h"
#include "meshqa/parameters.h"
#include "meshqa/results_table.h"

namespace meshqa {

class PluginRegistry;
class Progress;

// One distorted mesh and the metrics to score it with.
struct SweepJob {
  std::size_t index = 0;  // in the spec's order
  std::string model;      // the model's (or the pair's reference's) name
  std::string reference_file;
  std::string reference_hash;
  // A distortion job: the filter's point of the grid, as given (text for the table).
  const DistortionSpec* distortion = nullptr;
  std::map<std::string, ParamValue> parameters;
  // A pair job: the distorted file, its score and group.
  const PairSpec* pair = nullptr;
  std::string distorted_hash;
  // The content key of the distorted mesh (a distortion's output, or a pair's file).
  std::string distorted_key;
  std::string distorted_key_text;  // what the key hashes, for the cache's record
  // Estimated seconds: the plugins' declared costs times the vertex counts. Shards
  // are balanced, and cluster jobs ordered, by it.
  double cost = 0;
  // Estimated vertices of both meshes, for the memory estimate.
  double vertices = 0;
};

struct SweepPlan {
  const ExperimentSpec* spec = nullptr;
  std::vector<SweepJob> jobs;
};

// Hashes the input files and derives every key. \throw FileError for an unreadable file.
MESHQA_CORE_EXPORT SweepPlan plan_sweep(const ExperimentSpec& spec, const PluginRegistry& registry);

// The jobs of shard `index` of `count` (0-based), in job order. The jobs are dealt
// longest first, each to the shard with the least estimated work so far, so that the
// shards take about as long; the same plan always gives the same shards.
MESHQA_CORE_EXPORT std::vector<const SweepJob*> shard_jobs(const SweepPlan& plan, std::size_t index, std::size_t count);
// Every job, longest first (ties in job order): the order to hand them to a cluster.
MESHQA_CORE_EXPORT std::vector<const SweepJob*> jobs_by_cost(const SweepPlan& plan);

// What running a job in another process gave: its rows, or why there are none.
struct ElsewhereOutcome {
  bool ran = false;
  std::vector<ResultRow> rows;
  std::string reason;  // when !ran: "crashed (signal 11, SIGSEGV)"
};

struct SweepOptions {
  std::string out_dir;
  std::string cache_dir;  // empty: out_dir/cache (shards of one sweep may share one)
  std::string maps_dir;   // when set, every result's per-vertex maps are saved there (PLY)
  // Each finished (job, metric) as a line ("[3/24] bunny laplacian factor=0.3 msdm2: 0.31").
  std::function<void(const std::string& line)> log;
  // Problems that do not stop the sweep (a corrupt cache entry that is recomputed).
  std::function<void(const std::string& line)> warn;
  // When set, a job with anything to compute runs through this instead of in this
  // process (the CLI runs it in a child process, so that a plugin that crashes, runs
  // out of memory or overruns a time limit fails only its own rows). It gets the
  // labels of the metrics to compute and returns their rows, or the reason it gave
  // none. What the other process cached before it died is kept; when it died with
  // several metrics left, each is run again alone, so that the failure lands on the
  // metric that caused it. Jobs then run one after the other.
  std::function<ElsewhereOutcome(const SweepJob& job, const std::vector<std::string>& metrics)> run_elsewhere;
  // When set, a metric whose estimated memory (the meshes, plus its declared bytes
  // per vertex) is larger is not run: its row fails with the estimate.
  std::size_t max_memory = 0;
};

struct SweepCounts {
  std::size_t done = 0, cached = 0, failed = 0, not_applicable = 0, cancelled = 0;
  std::size_t total() const { return done + cached + failed + not_applicable + cancelled; }
  MESHQA_CORE_EXPORT SweepCounts& operator+=(const SweepCounts& o);
};

struct JobOutcome {
  std::vector<ResultRow> rows;
  SweepCounts counts;
};

// Shared across the jobs of one process: loaded reference meshes, by file.
class MESHQA_CORE_EXPORT ModelCache {
 public:
  ModelCache();
  ~ModelCache();
  std::shared_ptr<const Mesh> get(const std::string& file);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Runs one job: the distorted mesh from the cache or the filter, then each metric
// from the cache or evaluate(). Writes what it computed into the cache. Never
// throws for a metric's or the distortion's sake: their failures are rows.
MESHQA_CORE_EXPORT JobOutcome run_job(const SweepPlan& plan, const SweepJob& job, const PluginRegistry& registry,
                                      const SweepOptions& options, ModelCache& models, Progress& progress);

struct SweepResult {
  std::vector<ResultRow> rows;  // in job order
  SweepCounts counts;
  bool cancelled = false;
};

// Runs the given jobs side by side (TBB) and writes the tables of their rows into
// options.out_dir: results.csv, results.json, results-wide.csv, tables.md.
MESHQA_CORE_EXPORT SweepResult run_sweep(const SweepPlan& plan, const std::vector<const SweepJob*>& jobs,
                                         const PluginRegistry& registry, const SweepOptions& options,
                                         Progress& progress);

// The four tables of a set of rows, written atomically into a folder.
MESHQA_CORE_EXPORT void write_tables(const std::vector<ResultRow>& rows, const std::string& out_dir);

// One failed row per metric of a job that has no result at all (a shard that did
// not finish, a task that was lost), with the reason: a missing result is never
// silently left out of a merged table.
MESHQA_CORE_EXPORT std::vector<ResultRow> missing_rows(const SweepPlan& plan, const SweepJob& job,
                                                       const PluginRegistry& registry, const std::string& reason);

// "12 done, 12 cached, 1 failed, 2 not applicable"
MESHQA_CORE_EXPORT std::string summary_text(const SweepCounts& counts);

}  // namespace meshqa
