// SPDX-License-Identifier: GPL-3.0-or-later
// Verbs for experiments over corpora: sweep, merge, correlate, plot.
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "child_job.h"
#include "commands.h"
#include "meshqa/error.h"
#include "meshqa/experiment.h"
#include "meshqa/io.h"
#include "meshqa/progress.h"
#include "meshqa/registry.h"
#include "meshqa/result.h"
#include "meshqa/results_table.h"
#include "meshqa/sweep.h"
#include "terminal.h"

namespace meshqa::cli {
namespace {

struct Shard {
  std::size_t index = 0;  // 0-based
  std::size_t count = 1;
};

std::optional<long> environment_number(const char* name) {
  const char* text = std::getenv(name);
  if (!text || !*text) return std::nullopt;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0') throw Error(std::string(name) + " is '" + text + "', not a number");
  return value;
}

// `--shard slurm`: the shard of this Slurm array task, from the variables Slurm sets
// (an array of --array=MIN-MAX has MAX - MIN + 1 tasks).
Shard slurm_shard() {
  const auto id = environment_number("SLURM_ARRAY_TASK_ID");
  if (!id)
    throw UsageError("meshqa sweep: --shard slurm runs in a Slurm job array, and SLURM_ARRAY_TASK_ID is not set");
  const long min = environment_number("SLURM_ARRAY_TASK_MIN").value_or(0);
  const auto max = environment_number("SLURM_ARRAY_TASK_MAX");
  const auto count = environment_number("SLURM_ARRAY_TASK_COUNT");
  const long n = count ? *count : max ? *max - min + 1 : 0;
  if (n < 1 || *id < min || *id - min >= n)
    throw Error("Slurm array task " + std::to_string(*id) + " does not fit the array's bounds (min " +
                std::to_string(min) + ", " + std::to_string(n) + " tasks)");
  return {static_cast<std::size_t>(*id - min), static_cast<std::size_t>(n)};
}

Shard parse_shard(const std::string& text) {
  if (text == "slurm") return slurm_shard();
  int k = 0, n = 0;
  auto slash = text.find('/');
  bool ok = slash != std::string::npos;
  if (ok) {
    auto r1 = std::from_chars(text.data(), text.data() + slash, k);
    auto r2 = std::from_chars(text.data() + slash + 1, text.data() + text.size(), n);
    ok = r1.ec == std::errc() && r2.ec == std::errc() && r2.ptr == text.data() + text.size() && n >= 1 && k >= 1 &&
         k <= n;
  }
  if (!ok) throw UsageError("meshqa sweep: --shard needs K/N with 1 <= K <= N, or slurm, got '" + text + "'");
  return {static_cast<std::size_t>(k - 1), static_cast<std::size_t>(n)};
}

std::size_t positive_count(const Arguments& args, const char* option) {
  const std::string text = *args.value(option);
  std::size_t n = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (ec != std::errc() || ptr != text.data() + text.size() || n < 1)
    throw UsageError(std::string("--") + option + " needs a positive number, got '" + text + "'");
  return n;
}

std::string absolute(const std::string& path) { return std::filesystem::absolute(path).lexically_normal().string(); }

std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// `--slurm N`: an sbatch script for an N-task array whose tasks each run one shard
// into OUT/shards/K with the cache shared in OUT/cache, a merge job that runs after
// the array whatever became of its tasks (afterany: a failed task must be reported
// by the merge, which afterok would never run), and the command that submits both.
int write_slurm_scripts(const Arguments& args, std::size_t tasks) {
  const std::string out = absolute(*args.value("out")), spec = absolute(args.positionals[0]);
  const std::string program = program_file().string();
  const std::filesystem::path dir = std::filesystem::path(out) / "slurm";
  std::filesystem::create_directories(dir / "logs");
  std::string maps = args.value("maps") ? " --maps " + shell_quoted(absolute(*args.value("maps"))) : "";
  const std::string array =
      "#!/bin/bash\n# A meshqa sweep as a Slurm job array: task K runs shard K of " + std::to_string(tasks) +
      ".\n"
      "#SBATCH --job-name=meshqa-sweep\n#SBATCH --array=0-" +
      std::to_string(tasks - 1) +
      "\n"
      "#SBATCH --output=" +
      (dir / "logs" / "task-%a.log").string() +
      "\n"
      "# Add your site's options here (#SBATCH --cpus-per-task, --mem, --time, --partition).\n"
      "exec " +
      shell_quoted(program) + " sweep " + shell_quoted(spec) + " -o " + shell_quoted(out) +
      "/shards/$SLURM_ARRAY_TASK_ID --cache " + shell_quoted(out + "/cache") + maps + " --shard slurm --quiet\n";
  const std::string merge =
      "#!/bin/bash\n# Joins the shards of the array; reports the tasks that left no results.\n"
      "#SBATCH --job-name=meshqa-merge\n#SBATCH --output=" +
      (dir / "logs" / "merge.log").string() +
      "\n"
      "exec " +
      shell_quoted(program) + " merge " + shell_quoted(out + "/shards") + " -o " + shell_quoted(out) + " --spec " +
      shell_quoted(spec) + " --shards " + std::to_string(tasks) + "\n";
  const std::string submit =
      "#!/bin/bash\n# Submits the array, then the merge once every task of it has ended.\nset -eu\n"
      "array=$(sbatch --parsable " +
      shell_quoted((dir / "sweep.sbatch").string()) +
      ")\n"
      "merge=$(sbatch --parsable --dependency=afterany:${array%%;*} " +
      shell_quoted((dir / "merge.sbatch").string()) +
      ")\n"
      "echo \"array job $array, merge job $merge\"\n";
  write_file_atomically(dir / "sweep.sbatch", array);
  write_file_atomically(dir / "merge.sbatch", merge);
  write_file_atomically(dir / "submit.sh", submit);
  std::filesystem::permissions(dir / "submit.sh", std::filesystem::perms::owner_exec,
                               std::filesystem::perm_options::add);
  std::printf("wrote %s/sweep.sbatch (%zu array tasks) and %s/merge.sbatch; submit both with:\n  bash %s/submit.sh\n",
              dir.c_str(), tasks, dir.c_str(), dir.c_str());
  return 0;
}

// `--job K`: job K (1-based, in the spec's order) alone, in this process, its tables
// written to the output folder: what an isolated sweep runs in each child process.
// With --job-metrics, only the metrics of those labels.
int run_one_job(const ExperimentSpec& spec, const PluginRegistry& registry, SweepOptions options, std::size_t number,
                const std::optional<std::string>& metrics) {
  ExperimentSpec only = spec;
  if (metrics) {
    const std::vector<std::string> labels = split_list(*metrics);
    only.metrics.clear();
    for (const MetricSpec& m : spec.metrics)
      if (std::find(labels.begin(), labels.end(), m.label) != labels.end()) only.metrics.push_back(m);
  }
  const SweepPlan plan = plan_sweep(only, registry);
  if (number > plan.jobs.size())
    throw UsageError("meshqa sweep: --job " + std::to_string(number) + ", but the spec has " +
                     std::to_string(plan.jobs.size()) + " jobs");
  options.log = nullptr;
  Progress progress;
  install_interrupt_handler(progress);
  const SweepResult result = run_sweep(plan, {&plan.jobs[number - 1]}, registry, options, progress);
  remove_interrupt_handler();
  return result.cancelled ? 130 : result.counts.failed > 0 ? 1 : 0;
}

// Each job in a child process of this program, with the limits asked for.
std::function<ElsewhereOutcome(const SweepJob&, const std::vector<std::string>&)> child_runner(
    const Arguments& args, const SweepOptions& options, Progress& progress) {
  ChildLimits limits;
  if (const auto text = args.value("time-limit")) {
    const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), limits.seconds);
    if (ec != std::errc() || end != text->data() + text->size() || !(limits.seconds > 0))
      throw UsageError("--time-limit needs a positive number of seconds, got '" + *text + "'");
  }
  if (const auto text = args.value("max-memory")) limits.memory = parse_size(*text, "max-memory");
  std::vector<std::string> base = {program_file().string(),
                                   "sweep",
                                   absolute(args.positionals[0]),
                                   "--cache",
                                   absolute(options.cache_dir.empty() ? options.out_dir + "/cache" : options.cache_dir),
                                   "--quiet"};
  if (!options.maps_dir.empty()) base.insert(base.end(), {"--maps", absolute(options.maps_dir)});
  if (const auto threads = args.value("threads")) base.insert(base.end(), {"--threads", *threads});
  if (const auto memory = args.value("max-memory")) base.insert(base.end(), {"--max-memory", *memory});
  const std::string jobs_dir = absolute(options.out_dir) + "/.jobs";
  return [base, jobs_dir, limits, &progress](const SweepJob& job, const std::vector<std::string>& metrics) {
    const std::string dir = jobs_dir + "/" + std::to_string(job.index + 1);
    std::vector<std::string> argv = base;
    std::string labels;
    for (const std::string& m : metrics) labels += (labels.empty() ? "" : ",") + m;
    argv.insert(argv.end(), {"-o", dir, "--job", std::to_string(job.index + 1), "--job-metrics", labels});
    ElsewhereOutcome outcome = run_child_job(argv, dir, limits, progress);
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
    return outcome;
  };
}

}  // namespace

int run_sweep_command(PluginRegistry& registry, const Arguments& args) {
  const auto out = args.value("out");
  if (!out) throw UsageError("meshqa sweep: no output folder: give -o DIR (see meshqa sweep --help)");
  if (args.value("slurm") && args.value("shard"))
    throw UsageError("meshqa sweep: --slurm writes the scripts that run the shards; drop --shard");
  const Shard shard = args.value("shard") ? parse_shard(*args.value("shard")) : Shard{};
  const ExperimentSpec spec = read_spec(args.positionals[0], registry);  // every problem of the spec, before any job
  if (args.value("slurm")) return write_slurm_scripts(args, positive_count(args, "slurm"));
  const SweepPlan plan = plan_sweep(spec, registry);
  SweepOptions options;
  options.out_dir = *out;
  options.cache_dir = args.value("cache").value_or("");
  options.maps_dir = args.value("maps").value_or("");
  if (!args.quiet()) options.log = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  options.warn = [](const std::string& line) { std::fprintf(stderr, "meshqa: warning: %s\n", line.c_str()); };
  if (const auto text = args.value("max-memory")) options.max_memory = parse_size(*text, "max-memory");
  if (args.value("job"))
    return run_one_job(spec, registry, options, positive_count(args, "job"), args.value("job-metrics"));

  ProgressBar bar(args.quiet());
  Progress progress(bar.sink());
  if (args.flag("in-process") && args.value("time-limit"))
    throw UsageError("meshqa sweep: --time-limit stops a job's own process; drop --in-process");
  if (!args.flag("in-process")) options.run_elsewhere = child_runner(args, options, progress);
  install_interrupt_handler(progress);
  const SweepResult result = run_sweep(plan, shard_jobs(plan, shard.index, shard.count), registry, options, progress);
  remove_interrupt_handler();
  bar.finish();
  std::error_code ignored;
  std::filesystem::remove(std::filesystem::path(options.out_dir) / ".jobs", ignored);  // only when empty
  if (result.cancelled) {
    std::fprintf(stderr,
                 "meshqa: interrupted (%s); the finished results are cached in %s, run the same command to resume\n",
                 summary_text(result.counts).c_str(), options.out_dir.c_str());
    return 130;
  }
  std::fputs(to_markdown(result.rows).c_str(), stdout);
  std::fprintf(stderr, "meshqa: %s; wrote %s/results.csv, results.json, results-wide.csv and tables.md\n",
               summary_text(result.counts).c_str(), options.out_dir.c_str());
  if (result.counts.failed > 0) {
    std::fprintf(stderr, "meshqa: error: %zu results failed (status \"failed\" in the tables, with the reason)\n",
                 result.counts.failed);
    return 1;
  }
  return 0;
}

namespace {

// The results tables under a folder: its own, or those of its shard folders.
std::vector<std::string> tables_in(const std::string& input) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(input)) return {input};
  if (fs::exists(fs::path(input) / "results.json")) return {(fs::path(input) / "results.json").string()};
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(input))
    if (entry.is_directory() && fs::exists(entry.path() / "results.json"))
      found.push_back((entry.path() / "results.json").string());
  std::sort(found.begin(), found.end());
  return found;
}

// With --spec and --shards: a failed row for every (job, metric) that no input holds,
// naming the shard that should have made it.
std::vector<ResultRow> missing_from(const std::vector<ResultRow>& merged, const Arguments& args,
                                    PluginRegistry& registry) {
  registry.load_default_locations(program_folder());
  const ExperimentSpec spec = read_spec(*args.value("spec"), registry);
  const SweepPlan plan = plan_sweep(spec, registry);
  std::set<std::string> have;
  for (const ResultRow& r : merged) have.insert(r.key);
  const std::size_t shards = positive_count(args, "shards");
  std::vector<ResultRow> missing;
  for (std::size_t k = 0; k < shards; ++k)
    for (const SweepJob* job : shard_jobs(plan, k, shards)) {
      const std::string reason = "no result: shard " + std::to_string(k) + " of " + std::to_string(shards) +
                                 " (Slurm array task " + std::to_string(k) + ") did not finish it";
      for (ResultRow& row : missing_rows(plan, *job, registry, reason))
        if (!have.count(row.key)) missing.push_back(std::move(row));
    }
  return missing;
}

}  // namespace

int run_merge(const Arguments& args) {
  const auto out = args.value("out");
  if (!out) throw UsageError("meshqa merge: no output folder: give -o DIR (see meshqa merge --help)");
  if (args.value("spec").has_value() != args.value("shards").has_value())
    throw UsageError("meshqa merge: --spec and --shards go together (the sweep the shards belong to)");
  std::vector<ResultRow> merged;
  std::set<std::string> seen;
  for (const auto& input : args.positionals)
    for (const auto& file : tables_in(input))
      for (auto& row : read_results(file))
        if (seen.insert(row.job_key() + "|" + row.quantity).second) merged.push_back(std::move(row));
  if (args.value("spec")) {
    PluginRegistry registry;
    for (ResultRow& row : missing_from(merged, args, registry)) merged.push_back(std::move(row));
  }
  write_tables(merged, *out);
  std::fputs(to_markdown(merged).c_str(), stdout);
  std::size_t failed = 0;
  for (const ResultRow& r : merged) failed += r.status == "failed";
  if (failed > 0) {
    std::fprintf(stderr, "meshqa: error: %zu results failed or are missing (status \"failed\", with the reason)\n",
                 failed);
    return 1;
  }
  return 0;
}

namespace {

// The folder that holds the meshqa Python package: build/python in the build tree,
// the installed dist-packages folder otherwise.
std::string python_package_root() {
  const std::filesystem::path bin = program_file().parent_path();
  for (const std::filesystem::path& candidate : {bin / "../python", bin / MESHQA_BIN_TO_PYTHON_PACKAGES}) {
    if (std::filesystem::exists(candidate / "meshqa" / "__init__.py")) return candidate.lexically_normal().string();
  }
  throw Error("the meshqa Python module is not installed beside this program; `" + std::string(MESHQA_PYTHON) +
              " -m meshqa." + "...` is what runs plots and correlations (python3-dev and pybind11-dev build it)");
}

// Statistics and figures are scipy's and matplotlib's, through the Python module:
// the verb's line, already checked, is handed to `MESHQA_PYTHON -m meshqa.MODULE`
// (the interpreter CMake found, not the first python3 on PATH).
[[noreturn]] void run_python(const char* module, const std::vector<std::string>& arguments) {
  const std::string root = python_package_root();
  const char* old = std::getenv("PYTHONPATH");
  const std::string path = root + (old && *old ? ":" + std::string(old) : "");
  setenv("PYTHONPATH", path.c_str(), 1);
  std::vector<std::string> words = {MESHQA_PYTHON, "-m", std::string("meshqa.") + module};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  argv.reserve(words.size() + 1);
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  execv(MESHQA_PYTHON, argv.data());
  throw Error(std::string("cannot run ") + MESHQA_PYTHON + ": " + std::strerror(errno));
}

void pass_value(const Arguments& args, const char* name, std::vector<std::string>& out) {
  if (const auto v = args.value(name)) out.insert(out.end(), {std::string("--") + name, *v});
}

void pass_flag(const Arguments& args, const char* name, std::vector<std::string>& out) {
  if (args.flag(name)) out.push_back(std::string("--") + name);
}

}  // namespace

int run_correlate(const Arguments& args) {
  if (args.flag("json") && args.flag("csv")) throw UsageError("meshqa correlate: --json and --csv exclude each other");
  if (const auto fit = args.value("fit"); fit && *fit != "logistic" && *fit != "gaussian" && *fit != "none")
    throw UsageError("meshqa correlate: --fit is logistic, gaussian or none, not '" + *fit + "'");
  std::vector<std::string> words = args.positionals;
  pass_flag(args, "json", words);
  pass_flag(args, "csv", words);
  pass_value(args, "out", words);
  pass_value(args, "fit", words);
  pass_value(args, "plot", words);
  run_python("correlation", words);
}

int run_plot_tool(const Arguments& args) {
  const auto out = args.value("out");
  if (!out)
    throw UsageError("meshqa plot: no output file: give -o FILE.png|FILE.svg|FILE.pdf (see meshqa plot --help)");
  std::vector<std::string> words = {args.positionals[0]};
  pass_value(args, "out", words);
  pass_flag(args, "normalise", words);
  pass_flag(args, "log", words);
  pass_value(args, "metrics", words);
  run_python("plots", words);
}

}  // namespace meshqa::cli
