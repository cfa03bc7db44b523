add_library(meshqa_msdm2 STATIC msdm2.cpp nested_windows.cpp)
target_include_directories(meshqa_msdm2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshqa_msdm2 PUBLIC meshqa_curvature meshqa::core TBB::tbb)
meshqa_set_warnings(meshqa_msdm2)
meshqa_use_pch(meshqa_msdm2)

meshqa_add_plugin(meshqa_plugin_msdm2 SOURCES plugin.cpp LIBRARIES meshqa_msdm2)
# The window walk's vector lanes compute with separate multiplies and adds; without
# contraction into FMA its plain code rounds as they do on every target. Its flags
# differ from the precompiled header's, so it is built without it.
set_source_files_properties(nested_windows.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off" SKIP_PRECOMPILE_HEADERS ON)
