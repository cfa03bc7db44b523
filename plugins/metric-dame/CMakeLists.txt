add_library(meshqa_dame STATIC dame.cpp occlusion.cpp)
target_include_directories(meshqa_dame PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshqa_dame PUBLIC meshqa::core TBB::tbb PRIVATE meshqa_geometry)
meshqa_set_warnings(meshqa_dame)
meshqa_use_pch(meshqa_dame)

meshqa_add_plugin(meshqa_plugin_dame SOURCES plugin.cpp LIBRARIES meshqa_dame meshqa_geometry)
# The AVX-512 lanes must round like the plain code: GCC would contract their
# multiplies and adds into FMA. Its flags differ from the precompiled header's, so
# it is built without it.
set_source_files_properties(occlusion.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off" SKIP_PRECOMPILE_HEADERS ON)
