add_library(meshqa_dame STATIC dame.cpp occlusion.cpp)
target_include_directories(meshqa_dame PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshqa_dame PUBLIC meshqa::core TBB::tbb PRIVATE meshqa_geometry)
meshqa_set_warnings(meshqa_dame)
meshqa_use_pch(meshqa_dame)

meshqa_add_plugin(meshqa_plugin_dame SOURCES plugin.cpp LIBRARIES meshqa_dame meshqa_geometry)
