// SPDX-License-Identifier: GPL-3.0-or-later
// The sweep's cache is keyed on content, not on labels: each way a label-keyed
// cache served wrong numbers is a case here. Also: a failure is never a number
// and is retried, specs are validated completely before any job, corpora come as
// folders, globs and pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "meshqa/error.h"
#include "meshqa/experiment.h"
#include "meshqa/io.h"
#include "meshqa/progress.h"
#include "meshqa/registry.h"
#include "meshqa/sdk.h"
#include "meshqa/sweep.h"
#include "test_meshes.h"

namespace meshqa {
namespace {
namespace fs = std::filesystem;

struct Counting {
  double offset = 0;  // added to the mean displacement, so that parameters show
};

// A metric with a version we can bump and a switch that makes it fail.
std::shared_ptr<const Metric> probe_metric(const std::string& version, bool fail) {
  MetricInfo info;
  info.id = "probe";
  info.name = "probe";
  info.version = version;
  info.requirements = {Requirement::SameVertexCount};
  info.worst = HUGE_VAL;
  ParamBinding<Counting> p;
  p.bind("offset", &Counting::offset).with_range(0, 100);
  return make_metric(info, p, [fail](const Mesh& ref, const Mesh& dist, const Counting& c, Progress&) {
    if (fail) throw PreconditionError("probe: asked to fail");
    double sum = 0;
    for (Vertex v : ref.vertices()) sum += std::sqrt(CGAL::squared_distance(ref.point(v), dist.point(v)));
    MetricResult r;
    r.add("probe", c.offset + sum / static_cast<double>(ref.number_of_vertices()));
    r.add("vertices", static_cast<double>(ref.number_of_vertices()));
    return r;
  });
}

class Sweep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("meshqa-sweep-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "models");
    write_mesh(test::sphere(2), dir_ / "models" / "ball.off");
    write_mesh(test::grid(6), dir_ / "models" / "sheet.off");
    use_probe("1.0", false);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A registry with the built plugins and the probe metric.
  void use_probe(const std::string& version, bool fail) {
    registry_ = std::make_unique<PluginRegistry>();
    registry_->load_directory(MESHQA_PLUGIN_DIR);
    registry_->add(probe_metric(version, fail));
  }

  fs::path spec_file(const std::string& text) {
    const fs::path file = dir_ / "spec.json";
    std::ofstream(file) << text;
    return file;
  }

  SweepResult run(const std::string& spec_text, std::size_t max_memory = 0) {
    const ExperimentSpec spec = read_spec(spec_file(spec_text).string(), *registry_);
    const SweepPlan plan = plan_sweep(spec, *registry_);
    std::vector<const SweepJob*> jobs;
    for (const auto& j : plan.jobs) jobs.push_back(&j);
    SweepOptions options;
    options.max_memory = max_memory;
    options.out_dir = (dir_ / "out").string();
    options.warn = [this](const std::string& line) { warnings_.push_back(line); };
    Progress progress;
    return run_sweep(plan, jobs, *registry_, options, progress);
  }

  static const ResultRow& headline(const SweepResult& r, const std::string& model, const std::string& metric,
                                   const std::string& factor = "") {
    for (const auto& row : r.rows)
      if (row.headline && row.model == model && row.metric == metric &&
          (factor.empty() || row.parameters.at("factor") == factor))
        return row;
    throw std::runtime_error("no row for " + model + " " + metric);
  }

  std::vector<std::string> problems_of(const std::string& spec_text) {
    try {
      read_spec(spec_file(spec_text).string(), *registry_);
    } catch (const SpecError& e) {
      return e.problems();
    }
    return {};
  }

  fs::path dir_;
  std::unique_ptr<PluginRegistry> registry_;
  std::vector<std::string> warnings_;
};

const char* kSpec = R"({"models": ["models/"],
  "distortions": [{"label": "smooth", "filter": "laplacian", "grid": {"factor": [0.1, 0.4], "iterations": 3}}],
  "metrics": ["probe"]})";

TEST_F(Sweep, ARerunReusesEveryResultAndTouchingAFileChangesNothing) {
  const SweepResult first = run(kSpec);
  EXPECT_EQ(first.counts.done, 4u);
  EXPECT_EQ(first.counts.cached, 0u);
  const auto before = fs::last_write_time(dir_ / "models" / "ball.off");
  fs::last_write_time(dir_ / "models" / "ball.off", before + std::chrono::hours(1));  // touch, same bytes
  const SweepResult second = run(kSpec);
  EXPECT_EQ(second.counts.cached, 4u);
  EXPECT_EQ(second.counts.done, 0u);
  EXPECT_EQ(headline(second, "ball", "probe", "0.4").value, headline(first, "ball", "probe", "0.4").value);
}

TEST_F(Sweep, AModelOverwrittenWithAnotherMeshIsRecomputed) {
  const SweepResult first = run(kSpec);
  write_mesh(test::sphere(1, 3.0), dir_ / "models" / "ball.off");  // same name, another mesh
  const SweepResult second = run(kSpec);
  EXPECT_EQ(second.counts.cached, 2u);  // the sheet's results
  EXPECT_EQ(second.counts.done, 2u);    // the ball's, recomputed
  EXPECT_NE(headline(second, "ball", "probe", "0.1").value, headline(first, "ball", "probe", "0.1").value);
  bool found = false;
  for (const auto& row : second.rows)
    if (row.model == "ball" && row.quantity == "vertices") {
      EXPECT_EQ(row.value, 42);  // a level-1 sphere
      found = true;
    }
  EXPECT_TRUE(found);
}

TEST_F(Sweep, APluginVersionBumpRecomputes) {
  run(kSpec);
  use_probe("1.1", false);
  const SweepResult again = run(kSpec);
  EXPECT_EQ(again.counts.done, 4u);
  EXPECT_EQ(again.counts.cached, 0u);
}

TEST_F(Sweep, ChangedParametersUnderTheSameLabelAreRecomputed) {
  const SweepResult first = run(R"({"models": ["models/ball.off"],
    "distortions": [{"filter": "laplacian", "grid": {"factor": 0.2}}],
    "metrics": [{"metric": "probe", "label": "p", "params": {"offset": 1}}]})");
  const SweepResult second = run(R"({"models": ["models/ball.off"],
    "distortions": [{"filter": "laplacian", "grid": {"factor": 0.2}}],
    "metrics": [{"metric": "probe", "label": "p", "params": {"offset": 5}}]})");
  EXPECT_EQ(second.counts.cached, 0u);
  EXPECT_NEAR(headline(second, "ball", "p").value - headline(first, "ball", "p").value, 4.0, 1e-12);
}

TEST_F(Sweep, OneMetricListedTwiceWithOtherParametersGivesTwoValues) {
  const SweepResult r = run(R"({"models": ["models/ball.off"],
    "distortions": [{"filter": "laplacian", "grid": {"factor": 0.2}}],
    "metrics": [{"metric": "probe", "label": "a", "params": {"offset": 0}},
                {"metric": "probe", "label": "b", "params": {"offset": 2}}]})");
  EXPECT_NEAR(headline(r, "ball", "b").value - headline(r, "ball", "a").value, 2.0, 1e-12);
}

TEST_F(Sweep, TwoDistortionsUnderOneLabelAreASpecError) {
  const auto problems = problems_of(R"({"models": ["models/ball.off"],
    "distortions": [{"label": "s", "filter": "laplacian"}, {"label": "s", "filter": "taubin"}],
    "metrics": ["probe"]})");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("duplicate distortion label 's'"), std::string::npos) << problems[0];
}

TEST_F(Sweep, ACorruptCacheEntryIsReportedByPathAndRecomputed) {
  run(kSpec);
  std::size_t corrupted = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "out" / "cache" / "results"))
    if (corrupted++ == 0) std::ofstream(entry.path(), std::ios::trunc) << "{\"key\": ";  // truncated
  const SweepResult again = run(kSpec);
  EXPECT_EQ(again.counts.done, 1u);
  EXPECT_EQ(again.counts.cached, 3u);
  ASSERT_EQ(warnings_.size(), 1u);
  EXPECT_NE(warnings_[0].find("cache/results/"), std::string::npos) << warnings_[0];
  EXPECT_NE(warnings_[0].find("corrupt cache entry"), std::string::npos) << warnings_[0];
}

TEST_F(Sweep, AFailureHasNoValueIsNotCachedAndIsRetried) {
  use_probe("1.0", true);
  const SweepResult failing = run(kSpec);
  EXPECT_EQ(failing.counts.failed, 4u);
  for (const auto& row : failing.rows) {
    EXPECT_EQ(row.status, "failed");
    EXPECT_TRUE(std::isnan(row.value)) << "a failure must not be a number";
    EXPECT_EQ(row.reason, "probe: asked to fail");
  }
  use_probe("1.0", false);  // the cause is fixed: a rerun computes them
  const SweepResult fixed = run(kSpec);
  EXPECT_EQ(fixed.counts.done, 4u);
  EXPECT_EQ(fixed.counts.failed, 0u);
}

TEST_F(Sweep, AMetricOverTheMemoryLimitIsNotRunAndSaysItsEstimate) {
  // ball.off has 162 vertices: 324 in the pair. rms declares nothing beyond the
  // meshes, hausdorff 300 bytes per vertex: 32 MB + 324 * 300 B and + 324 * 600 B.
  const char* spec = R"({"models": ["models/ball.off"],
    "distortions": [{"label": "smooth", "filter": "laplacian", "grid": {"factor": 0.2}}],
    "metrics": ["rms", "hausdorff"]})";
  const SweepResult r = run(spec, 32'150'000);
  EXPECT_EQ(headline(r, "ball", "rms").status, "done");
  const ResultRow& refused = headline(r, "ball", "hausdorff");
  EXPECT_EQ(refused.status, "failed");
  EXPECT_EQ(refused.reason,
            "not run: it would need about 32.19 MB (300 bytes per vertex as its plugin declares, on 324 vertices, plus "
            "the meshes), over --max-memory 32.15 MB");
  EXPECT_TRUE(std::isnan(refused.value));
}

TEST_F(Sweep, NotApplicableIsAStatusWithItsReason) {
  const SweepResult r = run(R"({"models": ["models/ball.off"],
    "distortions": [{"filter": "simplify", "grid": {"ratio": 0.5}}], "metrics": ["probe", "hausdorff"]})");
  EXPECT_EQ(r.counts.not_applicable, 1u);
  EXPECT_EQ(headline(r, "ball", "probe").status, "not-applicable");
  EXPECT_NE(headline(r, "ball", "probe").reason.find("correspondence"), std::string::npos);
  EXPECT_TRUE(headline(r, "ball", "hausdorff").has_value());
}

TEST_F(Sweep, EverySecondaryValueIsARow) {
  const SweepResult r = run(R"({"models": ["models/ball.off"],
    "distortions": [{"filter": "laplacian", "grid": {"factor": 0.3}}], "metrics": ["hausdorff"]})");
  std::set<std::string> quantities;
  for (const auto& row : r.rows) quantities.insert(row.quantity);
  for (const char* q : {"hausdorff", "ref_to_dist_mean", "dist_to_ref_rms", "hausdorff_relative"})
    EXPECT_TRUE(quantities.count(q)) << q;
}

TEST_F(Sweep, ASpecIsValidatedCompletelyBeforeAnyJob) {
  const auto problems = problems_of(R"({"models": ["models/ball.off", "models/none.off", "models/*.xyz"],
    "modles": [],
    "distortions": [{"filter": "laplacian", "grid": {"facter": [0.1], "factor": [2], "iterations": "many"}},
                    {"filter": "blur"}],
    "metrics": ["probe", "msdm3", {"metric": "probe", "params": {"ofset": 1}}]})");
  const std::vector<std::string> expected = {
      "spec.json: models[1]: no such file",
      "spec.json: models[2]: 'models/*.xyz' matches no mesh file",
      "spec.json: modles: unknown key",
      "spec.json: distortions[0].grid.facter: laplacian has no parameter 'facter' (its parameters: factor, "
      "iterations, preserve-boundaries, parallel)",
      "spec.json: distortions[0].grid.factor[0]:",
      "spec.json: distortions[0].grid.iterations:",
      "spec.json: distortions[1].filter: no filter named 'blur' (installed:",
      "spec.json: metrics[1]: no metric named 'msdm3' (installed:",
      "spec.json: metrics[2].params.ofset: probe has no parameter 'ofset' (its parameters: offset)",
  };
  std::string all;
  for (const auto& p : problems) all += p + "\n";
  for (const auto& e : expected) EXPECT_NE(all.find(e), std::string::npos) << "missing: " << e << "\nin:\n" << all;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(Sweep, AnIntegerTooLargeForItsTypeIsAProblemNotAConversion) {
  // Found by fuzzing the spec parser: UBSan flagged the conversion of 2.2e110.
  const auto problems = problems_of(R"({"models": ["models/ball.off"],
    "distortions": [{"filter": "laplacian", "grid": {"iterations": [2.2e110, -1e19, 5]}}], "metrics": ["probe"]})");
  ASSERT_EQ(problems.size(), 2u);
  const auto ends_with = [](const std::string& text, const std::string& tail) {
    return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
  };
  EXPECT_TRUE(ends_with(problems[0],
                        "spec.json: distortions[0].grid.iterations[0]: must be an integer, and 2.2e+110 is too large "
                        "for one"))
      << problems[0];
  EXPECT_TRUE(ends_with(problems[1],
                        "spec.json: distortions[0].grid.iterations[1]: must be an integer, and -1e+19 is too large "
                        "for one"))
      << problems[1];
}

TEST_F(Sweep, CorporaAsFoldersGlobsAndPairs) {
  const SweepResult globbed = run(R"({"models": ["models/b*.off"],
    "distortions": [{"filter": "noise", "grid": {"intensity": 0.01}}], "metrics": ["probe"]})");
  EXPECT_EQ(globbed.counts.done, 1u);
  EXPECT_EQ(globbed.rows.front().model, "ball");
  // Pairs: reference, distorted and a subjective score, scored as they are.
  write_mesh(test::sphere(2, 1.01), dir_ / "models" / "ball_big.off");
  {
    std::ofstream csv(dir_ / "pairs.csv");
    csv << "reference,distorted,mos,group\nmodels/ball.off,models/ball_big.off,3.5,scale\n"
           "models/ball.off,models/ball.off,5,identity\n";
  }
  const SweepResult pairs = run(R"({"pairs": "pairs.csv", "metrics": ["probe", "rms"]})");
  EXPECT_EQ(pairs.counts.done, 4u);
  const ResultRow& big = headline(pairs, "ball", "rms");
  EXPECT_EQ(big.distortion, "ball_big");
  EXPECT_EQ(big.mos, 3.5);
  EXPECT_EQ(big.group, "scale");
  EXPECT_NEAR(big.value, 0.01, 1e-12);  // every vertex moved by 1 %
}

TEST_F(Sweep, JobCostsComeFromThePluginsDeclarationsAndTheVertexCounts) {
  write_mesh(test::sphere(4), dir_ / "models" / "big.off");
  const ExperimentSpec spec = read_spec(spec_file(R"({"models": ["models/"],
    "distortions": [{"filter": "laplacian", "grid": {"factor": 0.1}}], "metrics": ["msdm2", "hausdorff"]})")
                                            .string(),
                                        *registry_);
  const SweepPlan plan = plan_sweep(spec, *registry_);
  std::map<std::string, double> cost;
  for (const auto& job : plan.jobs) cost[job.model] = job.cost;
  auto expected = [this](const Mesh& m) {
    const double n = static_cast<double>(m.number_of_vertices());
    const auto lap = registry_->find_filter("laplacian")->info();
    const auto msdm2 = registry_->find_metric("msdm2")->info();
    const auto hd = registry_->find_metric("hausdorff")->info();
    return lap.cost * n * 1e-6 + (msdm2.cost + hd.cost) * 2 * n * 1e-6 + hd.cost_per_call;
  };
  // The declared part; the rest is the fixed overhead of a job (reading, hashing).
  const double overhead = cost["ball"] - expected(test::sphere(2));
  EXPECT_GT(overhead, 0);
  EXPECT_LT(overhead, 0.05);
  // Growing the model adds the plugins' per-vertex costs, and a little for its I/O.
  const double declared = expected(test::sphere(4)) - expected(test::sphere(2));
  EXPECT_GT(cost["big"] - cost["ball"], declared);
  EXPECT_LT(cost["big"] - cost["ball"], 1.2 * declared);
  EXPECT_GT(cost["big"], cost["sheet"]);
}

TEST_F(Sweep, ShardsCoverEveryJobOnceAndAreBalancedLongestFirst) {
  // Costs 10, 9, ..., 1 over 3 shards: longest-first gives loads 19, 18, 18.
  write_mesh(test::sphere(3), dir_ / "models" / "mid.off");
  const ExperimentSpec spec = read_spec(spec_file(kSpec).string(), *registry_);
  SweepPlan plan = plan_sweep(spec, *registry_);
  plan.jobs.resize(std::min<std::size_t>(plan.jobs.size(), 6));
  ASSERT_EQ(plan.jobs.size(), 6u);
  for (int i = 0; i < 4; ++i) plan.jobs.push_back(plan.jobs[static_cast<std::size_t>(i)]);
  for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
    plan.jobs[i].index = i;
    plan.jobs[i].cost = static_cast<double>(10 - ((i * 7) % 10));  // a shuffled 10..1
  }
  std::vector<int> seen(plan.jobs.size(), 0);
  std::vector<double> loads;
  for (std::size_t k = 0; k < 3; ++k) {
    double load = 0;
    std::size_t previous = 0;
    const auto mine = shard_jobs(plan, k, 3);
    for (std::size_t i = 0; i < mine.size(); ++i) {
      ++seen[mine[i]->index];
      load += mine[i]->cost;
      if (i > 0) {
        EXPECT_GT(mine[i]->index, previous) << "a shard runs its jobs in the spec's order";
      }
      previous = mine[i]->index;
    }
    loads.push_back(load);
  }
  for (int n : seen) EXPECT_EQ(n, 1);
  std::sort(loads.begin(), loads.end());
  EXPECT_EQ(loads, (std::vector<double>{18, 18, 19}));
  const auto order = jobs_by_cost(plan);
  for (std::size_t i = 1; i < order.size(); ++i) EXPECT_GE(order[i - 1]->cost, order[i]->cost);
  EXPECT_THROW(shard_jobs(plan, 3, 3), Error);
}

TEST_F(Sweep, AJobWithNoResultBecomesFailedRowsNamingTheReason) {
  const ExperimentSpec spec = read_spec(spec_file(kSpec).string(), *registry_);
  const SweepPlan plan = plan_sweep(spec, *registry_);
  const auto rows = missing_rows(plan, plan.jobs.front(), *registry_, "shard 2 of 3 did not finish it");
  ASSERT_FALSE(rows.empty());
  for (const auto& r : rows) {
    EXPECT_EQ(r.status, "failed");
    EXPECT_EQ(r.reason, "shard 2 of 3 did not finish it");
    EXPECT_FALSE(r.has_value());
    EXPECT_EQ(r.model, plan.jobs.front().model);
  }
}

}  // namespace
}  // namespace meshqa
