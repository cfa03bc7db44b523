# meshqa_core: the mesh type, I/O, checks, parameters, progress, results, plugin
# interfaces and registry. Depends on CGAL, TBB and nettle (SHA-256), not on Qt: a
# process that runs metrics loads no Qt library (see plugin_module.h).
include(GenerateExportHeader)

add_library(meshqa_core SHARED
  src/colormap.cpp
  src/content_hash.cpp
  src/error.cpp
  src/experiment.cpp
  src/heap.cpp
  src/evaluation.cpp
  src/io_format.cpp
  src/io_off.cpp
  src/io_obj.cpp
  src/io_ply.cpp
  src/io_stl.cpp
  src/io_repair.cpp
  src/io_soup.cpp
  src/io_triangle.cpp
  src/io_write.cpp
  src/mesh_check.cpp
  src/metadata.cpp
  src/parameters.cpp
  src/progress.cpp
  src/result.cpp
  src/results_table.cpp
  src/sweep.cpp
  src/plugin.cpp
  src/registry.cpp
  src/elf_section.cpp
)
add_library(meshqa::core ALIAS meshqa_core)
set_target_properties(meshqa_core PROPERTIES
  OUTPUT_NAME meshqa
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME core)
generate_export_header(meshqa_core
  BASE_NAME MESHQA_CORE
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/meshqa/export.h)
target_include_directories(meshqa_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(meshqa_core
  PUBLIC meshqa_cgal TBB::tbb
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::NETTLE ${CMAKE_DL_LIBS})
target_compile_definitions(meshqa_core PRIVATE
  MESHQA_VERSION="${PROJECT_VERSION}"
  MESHQA_PLUGIN_RELDIR="${MESHQA_PLUGIN_RELDIR}"
  MESHQA_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${MESHQA_PLUGIN_INSTALL_DIR}"
  MESHQA_CGAL_VERSION="${CGAL_VERSION}")
meshqa_set_warnings(meshqa_core)

if(MESHQA_PCH)
  target_precompile_headers(meshqa_core PRIVATE src/pch_core.h)
  # A light PCH (kernel + Surface_mesh) that plugins, the CLI and tests reuse.
  add_library(meshqa_pch OBJECT src/pch_host.cpp)
  target_link_libraries(meshqa_pch PRIVATE meshqa_cgal TBB::tbb)
  target_include_directories(meshqa_pch PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/include)
  target_precompile_headers(meshqa_pch PRIVATE src/pch_host.h)
  meshqa_set_warnings(meshqa_pch)  # same flags as its consumers, or GCC rejects the PCH
endif()

# Gives a target the shared CGAL precompiled header when enabled.
function(meshqa_use_pch target)
  if(MESHQA_PCH)
    target_precompile_headers(${target} REUSE_FROM meshqa_pch)
  endif()
endfunction()
