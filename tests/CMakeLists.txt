include(GoogleTest)

set(MESHQA_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# LABELS host: the suites of the host itself (I/O, registry, sweeps, plugins through
# the registry, degenerate geometry), which CI also runs in the sanitized build.
function(meshqa_add_test_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} GTest::gtest)
  target_compile_definitions(${name} PRIVATE
    MESHQA_TEST_DATA_DIR="${MESHQA_TEST_DATA_DIR}"
    MESHQA_PLUGIN_DIR="${MESHQA_PLUGIN_OUTPUT_DIR}"
    MESHQA_FIXTURE_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins")
  meshqa_set_warnings(${name})
  meshqa_use_pch(${name})
  if(ARG_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "${ARG_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)
  endif()
endfunction()

# Core: I/O, checks, parameters, results.
meshqa_add_test_executable(test_core
  SOURCES test_io.cpp test_mesh_build.cpp test_mesh_check.cpp test_parameters.cpp test_result.cpp test_binding.cpp
    test_progress.cpp
    test_evaluation.cpp test_meshes.cpp
  LIBRARIES meshqa::core GTest::gtest_main
  LABELS host)

# Experiments: content-keyed cache, failures, spec validation, corpora.
meshqa_add_test_executable(test_sweep
  SOURCES test_sweep.cpp test_meshes.cpp qt_test_main.cpp
  LIBRARIES meshqa::core Qt6::Core
  LABELS host)
add_dependencies(test_sweep meshqa_plugins)

# Every plugin module the build makes, loaded through the registry.
meshqa_add_test_executable(test_plugins
  SOURCES test_plugins.cpp test_meshes.cpp qt_test_main.cpp
  LIBRARIES meshqa::core Qt6::Core
  LABELS host)
add_dependencies(test_plugins meshqa_plugins)

# Every metric on degenerate and extreme geometry; each case under a time limit.
add_executable(test_degenerate test_degenerate.cpp test_meshes.cpp qt_test_main.cpp)
target_link_libraries(test_degenerate PRIVATE meshqa::core Qt6::Core GTest::gtest)
target_compile_definitions(test_degenerate PRIVATE MESHQA_PLUGIN_DIR="${MESHQA_PLUGIN_OUTPUT_DIR}"
  MESHQA_TEST_DATA_DIR="${MESHQA_TEST_DATA_DIR}")
meshqa_set_warnings(test_degenerate)
meshqa_use_pch(test_degenerate)
gtest_discover_tests(test_degenerate DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120 LABELS host)
add_dependencies(test_degenerate meshqa_plugins)

# Algorithms, called directly (no plugin loading).
meshqa_add_test_executable(test_algorithms
  SOURCES test_laplacian.cpp test_3drwpsnr.cpp test_geometric.cpp test_meshes.cpp
  LIBRARIES meshqa_smoothing meshqa_3drwpsnr meshqa_geometric GTest::gtest_main)

# The registry, with real plugin modules and deliberately broken ones.
add_subdirectory(fixtures)
meshqa_add_test_executable(test_registry
  SOURCES test_registry.cpp qt_test_main.cpp
  LIBRARIES meshqa::core Qt6::Core
  LABELS host)
add_dependencies(test_registry meshqa_plugin_laplacian meshqa_plugin_3drwpsnr meshqa_plugin_geometric
  fixture_plugin_future fixture_plugin_cgal fixture_plugin_qt)

# End to end: the CLI on the bundled sample meshes.
add_test(NAME cli_end_to_end
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh" "$<TARGET_FILE:meshqa>" "${MESHQA_TEST_DATA_DIR}"
    "${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins/faulty")
set_tests_properties(cli_end_to_end PROPERTIES TIMEOUT 300)
if(MESHQA_SANITIZE)
  set_tests_properties(cli_end_to_end PROPERTIES ENVIRONMENT "MESHQA_TEST_SANITIZED=1")
endif()

# Files as exporters write them: repaired and reported on load, or refused.
add_test(NAME cli_real_world_files
  COMMAND Python3::Interpreter -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/cli/test_real_world.py")
set_tests_properties(cli_real_world_files PROPERTIES TIMEOUT 300 LABELS host
  ENVIRONMENT "MESHQA_CLI=$<TARGET_FILE:meshqa>")

# The MSDM2 benchmark script, once per timing: it fails when a value leaves MEPP2's by
# more than 2e-4 (the times it prints are not checked).
add_test(NAME bench_msdm2_script
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/bench-msdm2.py" --runs 1
    --build "${PROJECT_BINARY_DIR}" --meshqa "$<TARGET_FILE:meshqa>")
set_tests_properties(bench_msdm2_script PROPERTIES TIMEOUT 300)
# The same with a peer command run in turn (a stand-in that checks both files exist).
add_test(NAME bench_msdm2_script_with_peer
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/bench-msdm2.py" --runs 1
    --build "${PROJECT_BINARY_DIR}" --meshqa "$<TARGET_FILE:meshqa>"
    --mepp2 "test -f {original} -a -f {distorted}")
set_tests_properties(bench_msdm2_script_with_peer PROPERTIES TIMEOUT 300)
# Beside MeshLab where meshlabserver is installed, with its recorded figures where not.
add_test(NAME bench_peers_script
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/bench-peers.py" --runs 1 --samples 20000
    --build "${PROJECT_BINARY_DIR}" --meshqa "$<TARGET_FILE:meshqa>")
set_tests_properties(bench_peers_script PROPERTIES TIMEOUT 300)
# The ten-million-face benchmark on a pair of 208,000 faces (one Loop step): it
# fails when a metric gives no value.
add_test(NAME bench_huge_script
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/bench-huge.py" --loops 1
    --build "${PROJECT_BINARY_DIR}" --meshqa "$<TARGET_FILE:meshqa>")
set_tests_properties(bench_huge_script PROPERTIES TIMEOUT 300)

# Metric values computed independently with numpy from the papers' formulas and
# the documented definitions, against the CLI's.
set(python_env "MESHQA_CLI=$<TARGET_FILE:meshqa>;PYTHONPATH=${PROJECT_BINARY_DIR}/python")
file(GLOB pinned_tests "${CMAKE_CURRENT_SOURCE_DIR}/python/test_pinned_*.py")
add_test(NAME python_pinned_values COMMAND Python3::Interpreter -m pytest -q -p no:cacheprovider ${pinned_tests})
set_tests_properties(python_pinned_values PROPERTIES TIMEOUT 600 ENVIRONMENT "${python_env}")

# The Python module against the CLI, the documented example, and the statistics and
# figures of correlate and plot (skipped when the module is not built).
add_test(NAME python_module
  COMMAND Python3::Interpreter -m pytest -q -p no:cacheprovider
    "${CMAKE_CURRENT_SOURCE_DIR}/python/test_module.py" "${CMAKE_CURRENT_SOURCE_DIR}/python/test_examples.py"
    "${CMAKE_CURRENT_SOURCE_DIR}/python/test_study.py")
set_tests_properties(python_module PROPERTIES TIMEOUT 600 ENVIRONMENT "${python_env}")

# Sweeps on real cluster engines: a Dask LocalCluster, and a single-node Slurm
# cluster the test starts and stops (skipped without root or slurm-wlm).
add_test(NAME python_cluster_dask
  COMMAND Python3::Interpreter -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/python/test_cluster.py")
set_tests_properties(python_cluster_dask PROPERTIES TIMEOUT 600 ENVIRONMENT "${python_env}")
add_test(NAME cluster_slurm
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cluster/test_slurm.sh" "$<TARGET_FILE:meshqa>" "${MESHQA_TEST_DATA_DIR}")
set_tests_properties(cluster_slurm PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)

# The SDK: install, build the example plugin out of tree against the installed
# package, run it through the installed CLI.
add_test(NAME sdk_out_of_tree_plugin
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/sdk/test_sdk.sh"
    "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}/examples/metric-plugin" "${MESHQA_TEST_DATA_DIR}")
set_tests_properties(sdk_out_of_tree_plugin PROPERTIES TIMEOUT 600)

# Distortion filters against their defining properties.
meshqa_add_test_executable(test_distortions
  SOURCES test_distortions.cpp test_meshes.cpp
  LIBRARIES meshqa_distortion_basic meshqa_distortion_cgal meshqa_smoothing GTest::gtest_main)

# GL1/GL2 and 3DWPM1/3DWPM2.
meshqa_add_test_executable(test_gl_3dwpm
  SOURCES test_gl_3dwpm.cpp test_meshes.cpp
  LIBRARIES meshqa_gl meshqa_3dwpm meshqa_smoothing GTest::gtest_main)

# DAME and FMPD, directly and through their plugin modules.
meshqa_add_test_executable(test_dame_fmpd
  SOURCES test_dame_fmpd.cpp test_meshes.cpp
  LIBRARIES meshqa_dame meshqa_fmpd meshqa_smoothing meshqa::core Qt6::Core GTest::gtest_main)
add_dependencies(test_dame_fmpd meshqa_plugin_dame meshqa_plugin_fmpd)

# Result tables; the heap policy of the CLI and the Python module.
meshqa_add_test_executable(test_results_table
  SOURCES test_results_table.cpp test_heap.cpp
  LIBRARIES meshqa::core GTest::gtest_main)

# Curvature, MSDM and MSDM2, and the closest-point search MSDM2 matches with.
meshqa_add_test_executable(test_msdm
  SOURCES test_msdm.cpp test_closest_point_tree.cpp test_meshes.cpp
  LIBRARIES meshqa_curvature meshqa_msdm meshqa_msdm2 meshqa_smoothing GTest::gtest_main)

# Fuzz targets: replayed on their seeds and past findings here, fuzzed for a bounded
# time when MESHQA_FUZZ is on.
add_subdirectory(fuzz)

# What the tests labelled host and fuzz need: CI builds just this in the sanitized
# tree (scripts/build-sanitized.sh --checks), for time.
add_custom_target(meshqa_host_checks DEPENDS meshqa meshqa_plugins test_core test_sweep test_plugins
  test_degenerate test_registry fuzz_read_off fuzz_read_ply fuzz_read_obj fuzz_read_stl fuzz_spec fuzz_metadata
  fuzz_elf_section
  fuzz_session)
