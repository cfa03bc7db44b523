# meshqa_add_plugin(NAME SOURCES file... [LIBRARIES target...])
#
# Builds a meshqa plugin module: a shared module loaded at run time by the CLI, the
# viewer and the Python module. The sources define meshqa::plugin_providers() (see
# meshqa/sdk.h) and contain no Qt code. The function
#  - compiles them once (an object library),
#  - links them into a small program that writes the module's metadata (ids, roles,
#    parameter declarations, interface and CGAL versions) and runs it,
#  - and links them with a generated source that embeds that metadata in an ELF section
#    of the module and exports the one function the host calls (meshqa/plugin_module.h),
# so the host lists the module's plugins from the metadata without loading it. No Qt.
#
# Works inside the meshqa tree and, through find_package(meshqa), outside it. Outside,
# it builds optimised unless a build type is set, and `cmake --install` puts the module
# in MESHQA_PLUGIN_DESTINATION (by default the per-user folder the host searches,
# $XDG_DATA_HOME/meshqa/plugins or ~/.local/share/meshqa/plugins).
set(_MESHQA_PLUGIN_TEMPLATES "${CMAKE_CURRENT_LIST_DIR}")

function(meshqa_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "meshqa_add_plugin(${name}): SOURCES is required")
  endif()
  set(MESHQA_PLUGIN_NAME ${name})
  set(gen "${CMAKE_CURRENT_BINARY_DIR}/${name}_module")
  set(metadata "${gen}/meshqa_plugin.json")

  add_library(${name}_code OBJECT ${ARG_SOURCES})
  target_link_libraries(${name}_code PUBLIC meshqa::core ${ARG_LIBRARIES})
  set_target_properties(${name}_code PROPERTIES POSITION_INDEPENDENT_CODE ON)

  configure_file("${_MESHQA_PLUGIN_TEMPLATES}/meshqa_describe.cpp.in" "${gen}/${name}_describe.cpp" @ONLY)
  add_executable(${name}_describe "${gen}/${name}_describe.cpp")
  target_link_libraries(${name}_describe PRIVATE ${name}_code)
  add_custom_command(OUTPUT "${metadata}"
    COMMAND ${name}_describe "${metadata}"
    DEPENDS ${name}_describe
    COMMENT "Writing the metadata of plugin module ${name}")

  set(MESHQA_PLUGIN_METADATA "${metadata}")
  if(MESHQA_PLUGIN_METADATA MATCHES "[\"\\]")
    message(FATAL_ERROR "meshqa_add_plugin(${name}): the build folder's path may not hold \" or \\")
  endif()
  configure_file("${_MESHQA_PLUGIN_TEMPLATES}/meshqa_module.cpp.in" "${gen}/${name}_module.cpp" @ONLY)
  add_library(${name} MODULE "${gen}/${name}_module.cpp" "${metadata}")
  # The assembler includes the metadata: rebuilt when it changes.
  set_source_files_properties("${gen}/${name}_module.cpp" PROPERTIES OBJECT_DEPENDS "${metadata}")
  target_link_libraries(${name} PRIVATE ${name}_code)
  set_target_properties(${name} PROPERTIES PREFIX "")

  if(TARGET meshqa_core)  # inside the meshqa tree
    set_target_properties(${name} PROPERTIES
      LIBRARY_OUTPUT_DIRECTORY "${MESHQA_PLUGIN_OUTPUT_DIR}"
      INSTALL_RPATH "$ORIGIN/${MESHQA_PLUGIN_TO_LIB}")
    set_target_properties(${name}_describe PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${gen}")
    meshqa_set_warnings(${name}_code)
    meshqa_set_warnings(${name})
    meshqa_use_pch(${name}_code)
    install(TARGETS ${name} LIBRARY DESTINATION "${MESHQA_PLUGIN_INSTALL_DIR}")
    set_property(GLOBAL APPEND PROPERTY MESHQA_PLUGIN_TARGETS ${name})
  else()
    if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
      target_compile_options(${name}_code PRIVATE -O2)
    endif()
    target_compile_options(${name}_code PRIVATE -Wall -Wextra)
    set_target_properties(${name} PROPERTIES INSTALL_RPATH_USE_LINK_PATH TRUE)
    if(NOT MESHQA_PLUGIN_DESTINATION)
      if(DEFINED ENV{XDG_DATA_HOME} AND NOT "$ENV{XDG_DATA_HOME}" STREQUAL "")
        set(MESHQA_PLUGIN_DESTINATION "$ENV{XDG_DATA_HOME}/meshqa/plugins")
      else()
        set(MESHQA_PLUGIN_DESTINATION "$ENV{HOME}/.local/share/meshqa/plugins")
      endif()
    endif()
    install(TARGETS ${name} LIBRARY DESTINATION "${MESHQA_PLUGIN_DESTINATION}")
  endif()
endfunction()
