// SPDX-License-Identifier: GPL-3.0-or-later
// meshqa bench: time every metric on one pair, optionally made larger by
// subdivision at run time, and report seconds and vertices per second.
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <sstream>

#include "arguments.h"
#include "commands.h"
#include "meshqa/error.h"
#include "meshqa/evaluation.h"
#include "meshqa/io.h"
#include "meshqa/mesh.h"
#include "meshqa/progress.h"
#include "meshqa/registry.h"
#include "meshqa/result.h"
#include "terminal.h"

namespace meshqa::cli {
namespace {

Mesh apply_filter(PluginRegistry& registry, const std::string& id, const Mesh& input,
                  const std::map<std::string, std::string>& texts) {
  auto filter = registry.find_filter(id);
  if (!filter) throw Error("bench needs the '" + id + "' filter, which is not installed");
  Progress progress;
  return run_filter(*filter, input, resolve_parameters(filter->parameters(), &input, texts), progress);
}

std::string seconds_text(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", s);
  return buffer;
}

int whole_number(const Arguments& args, const char* option, int fallback) {
  const auto text = args.value(option);
  if (!text) return fallback;
  int n = 0;
  auto [ptr, ec] = std::from_chars(text->data(), text->data() + text->size(), n);
  if (ec != std::errc() || ptr != text->data() + text->size() || n < 0)
    throw UsageError(std::string("meshqa bench: --") + option + " needs a whole number, got '" + *text + "'");
  return n;
}

}  // namespace

int run_bench(PluginRegistry& registry, const Arguments& args) {
  const int subdivisions = whole_number(args, "subdivide", 0);
  const int repeat = std::max(1, whole_number(args, "repeat", 1));
  if (args.flag("load")) return run_load_bench(args.positionals, args.value("repeat") ? repeat : 5);

  Mesh reference = load_mesh(args, args.positionals[0]);
  if (subdivisions > 0)
    reference = apply_filter(registry, "subdivide", reference, {{"iterations", std::to_string(subdivisions)}});
  Mesh distorted = args.positionals.size() == 2 && subdivisions == 0
                       ? load_mesh(args, args.positionals[1])
                       : apply_filter(registry, "laplacian", reference, {{"factor", "0.3"}, {"iterations", "10"}});
  std::printf("pair: %zu vs %zu vertices%s\n", static_cast<std::size_t>(reference.number_of_vertices()),
              static_cast<std::size_t>(distorted.number_of_vertices()),
              args.positionals.size() == 2 && subdivisions == 0 ? "" : " (distorted = Laplacian f 0.3, 10 iterations)");

  std::vector<std::string> ids = split_list(args.value("metrics").value_or(""));
  if (ids.empty())
    for (const auto& m : registry.metrics()) ids.push_back(m->info().id);
  std::vector<std::vector<std::string>> rows = {
      {"metric", "seconds (best of " + std::to_string(repeat) + ")", "vertices/s", "value", "status"}};
  for (const auto& id : ids) {
    auto metric = registry.find_metric(id);
    if (!metric) throw Error("no metric named '" + id + "'");
    double best = HUGE_VAL;
    Evaluation e;
    for (int r = 0; r < repeat && (r == 0 || e.status == EvaluationStatus::Done); ++r) {
      Progress progress;
      e = evaluate(reference, distorted, {{metric, {}}}, progress).front();
      if (e.result) best = std::min(best, e.result->seconds);
    }
    if (e.status != EvaluationStatus::Done) {
      rows.push_back({id, "-", "-", "-", std::string(status_name(e.status)) + ": " + e.reason});
      continue;
    }
    const double rate = static_cast<double>(distorted.number_of_vertices()) / best;
    char rate_text[32];
    std::snprintf(rate_text, sizeof rate_text, "%.3g", rate);
    rows.push_back(
        {id, seconds_text(best), rate_text, format_number(e.result->headline().value), status_name(e.status)});
    std::fflush(stdout);
  }
  std::fputs(format_table(rows).c_str(), stdout);
  return 0;
}

}  // namespace meshqa::cli
