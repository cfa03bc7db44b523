add_library(meshqa_gl STATIC gl.cpp)
target_include_directories(meshqa_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshqa_gl PUBLIC meshqa::core TBB::tbb PRIVATE meshqa_geometry)
meshqa_set_warnings(meshqa_gl)
meshqa_use_pch(meshqa_gl)

meshqa_add_plugin(meshqa_plugin_gl SOURCES plugin.cpp LIBRARIES meshqa_gl meshqa_geometry)
