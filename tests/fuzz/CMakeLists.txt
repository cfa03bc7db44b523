# Fuzz targets for every mesh reader, the sweep spec parser, the viewer's session
# file, the plugin metadata and the ELF section reader that finds it. The ordinary build links each with a driver that
# runs it once on its seed corpus and on every input that once broke it
# (regressions/TARGET); with MESHQA_FUZZ they link libFuzzer and ctest also fuzzes
# each for MESHQA_FUZZ_SECONDS. Longer runs: docs/input.md.
set(fuzz_seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
set(fuzz_regressions "${CMAKE_CURRENT_SOURCE_DIR}/regressions")
set(fuzz_real_world "${MESHQA_TEST_DATA_DIR}/real-world")

add_library(meshqa_fuzz_common STATIC fuzz_common.cpp)
target_link_libraries(meshqa_fuzz_common PRIVATE meshqa::core)
meshqa_set_warnings(meshqa_fuzz_common)
if(NOT MESHQA_FUZZ)
  add_library(meshqa_fuzz_driver STATIC standalone_main.cpp)
  meshqa_set_warnings(meshqa_fuzz_driver)
endif()

# The limits every run uses: an input is at most 8 KiB, and anything that takes
# more than 10 s or 2 GiB for one is a finding.
set(fuzz_limits -max_len=8192 -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048)

# meshqa_add_fuzz_target(NAME OBJECT obj SEEDS dir... [LIBRARIES lib...] [DEPENDS target...])
function(meshqa_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "OBJECT" "SEEDS;LIBRARIES;DEPENDS" ${ARGN})
  add_executable(${name} $<TARGET_OBJECTS:${ARG_OBJECT}>)
  target_link_libraries(${name} PRIVATE meshqa_fuzz_common meshqa::core ${ARG_LIBRARIES})
  if(ARG_DEPENDS)
    add_dependencies(${name} ${ARG_DEPENDS})
  endif()
  set(inputs ${ARG_SEEDS})
  if(EXISTS "${fuzz_regressions}/${name}")
    list(APPEND inputs "${fuzz_regressions}/${name}")
  endif()
  if(MESHQA_FUZZ)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    # New inputs go to the first folder, in the build tree; the seeds stay as they are.
    set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus/${name}")
    file(MAKE_DIRECTORY "${work}" "${CMAKE_CURRENT_BINARY_DIR}/artifacts")
    add_test(NAME fuzz_${name}
      COMMAND ${name} -max_total_time=${MESHQA_FUZZ_SECONDS} ${fuzz_limits}
        "-artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}-" "${work}" ${inputs})
    math(EXPR limit "${MESHQA_FUZZ_SECONDS} + 120")
    set_tests_properties(fuzz_${name} PROPERTIES TIMEOUT ${limit} LABELS fuzz
      ENVIRONMENT "ASAN_OPTIONS=allocator_may_return_null=1:detect_leaks=0")
  else()
    target_link_libraries(${name} PRIVATE meshqa_fuzz_driver)
    add_test(NAME fuzz_replay_${name} COMMAND ${name} ${inputs})
    set_tests_properties(fuzz_replay_${name} PROPERTIES TIMEOUT 120 LABELS fuzz)
  endif()
endfunction()

# One object for the four readers: the executable's name picks the format.
add_library(fuzz_read_mesh_object OBJECT fuzz_read_mesh.cpp)
target_link_libraries(fuzz_read_mesh_object PRIVATE meshqa::core)
meshqa_set_warnings(fuzz_read_mesh_object)
meshqa_use_pch(fuzz_read_mesh_object)
foreach(format off ply obj stl)
  meshqa_add_fuzz_target(fuzz_read_${format} OBJECT fuzz_read_mesh_object
    SEEDS "${fuzz_seeds}/${format}" "${fuzz_real_world}")
endforeach()

add_library(fuzz_spec_object OBJECT fuzz_spec.cpp)
target_link_libraries(fuzz_spec_object PRIVATE meshqa::core)
target_compile_definitions(fuzz_spec_object PRIVATE MESHQA_FUZZ_SPEC_BASE_DIR="${MESHQA_TEST_DATA_DIR}")
meshqa_set_warnings(fuzz_spec_object)
meshqa_use_pch(fuzz_spec_object)
meshqa_add_fuzz_target(fuzz_spec OBJECT fuzz_spec_object SEEDS "${fuzz_seeds}/spec" DEPENDS meshqa_plugins)

add_library(fuzz_metadata_object OBJECT fuzz_metadata.cpp)
target_link_libraries(fuzz_metadata_object PRIVATE meshqa::core)
meshqa_set_warnings(fuzz_metadata_object)
meshqa_add_fuzz_target(fuzz_metadata OBJECT fuzz_metadata_object SEEDS "${fuzz_seeds}/metadata")

# The section reader is internal to the core library: compiled in here.
add_library(fuzz_elf_section_object OBJECT fuzz_elf_section.cpp "${PROJECT_SOURCE_DIR}/core/src/elf_section.cpp")
target_include_directories(fuzz_elf_section_object PRIVATE "${PROJECT_SOURCE_DIR}/core/src")
target_link_libraries(fuzz_elf_section_object PRIVATE meshqa::core)
meshqa_set_warnings(fuzz_elf_section_object)
meshqa_add_fuzz_target(fuzz_elf_section OBJECT fuzz_elf_section_object SEEDS "${fuzz_seeds}/elf")

# The viewer's session reader needs QtCore only, so it is fuzzed without the viewer.
add_library(fuzz_session_object OBJECT fuzz_session.cpp "${PROJECT_SOURCE_DIR}/viewer/src/document/session_read.cpp")
target_include_directories(fuzz_session_object PRIVATE "${PROJECT_SOURCE_DIR}/viewer/src")
target_link_libraries(fuzz_session_object PRIVATE meshqa::core Qt6::Core)
target_compile_definitions(fuzz_session_object PRIVATE QT_NO_KEYWORDS)
meshqa_set_warnings(fuzz_session_object)
meshqa_add_fuzz_target(fuzz_session OBJECT fuzz_session_object SEEDS "${fuzz_seeds}/session"
  LIBRARIES Qt6::Core DEPENDS meshqa_plugins)
