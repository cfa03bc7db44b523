// SPDX-License-Identifier: GPL-3.0-or-later
// The sweep spec parser: JSON text to a validated spec, then to the plan of jobs,
// with the plugins the build makes and the test meshes as the files it names.
// SpecError (every problem listed) and the library's Error are the only answers
// allowed besides a plan.
#include <cstdint>
#include <string>

#include "fuzz_common.h"
#include "meshqa/experiment.h"
#include "meshqa/registry.h"
#include "meshqa/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const meshqa::ExperimentSpec spec =
        meshqa::parse_spec(text, MESHQA_FUZZ_SPEC_BASE_DIR, meshqa::fuzz::file_name(), meshqa::fuzz::built_plugins());
    (void)meshqa::plan_sweep(spec, meshqa::fuzz::built_plugins());
  } catch (const meshqa::SpecError& e) {
    meshqa::fuzz::require(!e.problems().empty(), "a SpecError lists no problem");
    for (const std::string& problem : e.problems()) meshqa::fuzz::require_names_file(problem);
  } catch (const meshqa::Error&) {
  }
  return 0;
}
