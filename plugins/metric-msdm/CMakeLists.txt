add_library(meshqa_msdm STATIC msdm.cpp rank_pairing.cpp)
target_include_directories(meshqa_msdm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshqa_msdm PUBLIC meshqa_curvature meshqa::core TBB::tbb)
meshqa_set_warnings(meshqa_msdm)
meshqa_use_pch(meshqa_msdm)

meshqa_add_plugin(meshqa_plugin_msdm SOURCES plugin.cpp LIBRARIES meshqa_msdm)
# The pairing's vector lanes compute distances with separate multiplies and adds;
# without contraction into FMA its scalar scan rounds as they do on every target.
# Its flags differ from the precompiled header's, so it is built without it.
set_source_files_properties(rank_pairing.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off" SKIP_PRECOMPILE_HEADERS ON)
