// SPDX-License-Identifier: GPL-3.0-or-later
// meshqa: mesh filters and quality metrics from the command line.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "arguments.h"
#include "commands.h"
#include "meshqa/error.h"
#include "meshqa/experiment.h"
#include "meshqa/heap.h"
#include "terminal.h"

int main(int argc, char** argv) {
  meshqa::prepare_heap();
  meshqa::cli::install_signal_handlers();
  std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty()) {
    std::fputs(meshqa::cli::overview_help().c_str(), stderr);
    return 2;
  }
  if (words[0] == "--help" || words[0] == "-h") {
    std::fputs(meshqa::cli::overview_help().c_str(), stdout);
    return 0;
  }
  if (words[0] == "--version") {
    std::printf("meshqa %s\n", MESHQA_VERSION);
    return 0;
  }
  const meshqa::cli::VerbDecl* verb = meshqa::cli::find_verb(words[0]);
  if (!verb) {
    std::fprintf(stderr, "meshqa: unknown command '%s' (meshqa --help lists them)\n", words[0].c_str());
    return 2;
  }
  words.erase(words.begin());
  try {
    return meshqa::cli::run_verb(*verb, words);
  } catch (const meshqa::cli::UsageError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const meshqa::Cancelled&) {
    std::fprintf(stderr, "meshqa: cancelled\n");
    return 130;
  } catch (const meshqa::SpecError& e) {
    for (const std::string& problem : e.problems()) std::fprintf(stderr, "meshqa: error: %s\n", problem.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "meshqa: error: %s\n", e.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "meshqa: error: an unexpected failure (an exception that is not a std::exception)\n");
    return 1;
  }
}
