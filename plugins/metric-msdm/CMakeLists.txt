add_library(meshqa_msdm STATIC msdm.cpp rank_pairing.cpp window_walk.cpp)
target_include_directories(meshqa_msdm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshqa_msdm PUBLIC meshqa_curvature meshqa::core TBB::tbb)
meshqa_set_warnings(meshqa_msdm)
meshqa_use_pch(meshqa_msdm)

meshqa_add_plugin(meshqa_plugin_msdm SOURCES plugin.cpp LIBRARIES meshqa_msdm)
# The vector lanes of the pairing and of the window walk compute with separate
# multiplies and adds; without contraction into FMA their plain code rounds as they
# do on every target. Their flags differ from the precompiled header's, so they are
# built without it.
set_source_files_properties(rank_pairing.cpp window_walk.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off" SKIP_PRECOMPILE_HEADERS ON)
