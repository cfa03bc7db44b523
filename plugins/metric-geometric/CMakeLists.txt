add_library(meshqa_geometric STATIC geometric_distance.cpp)
target_include_directories(meshqa_geometric PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshqa_geometric PUBLIC meshqa::core TBB::tbb PRIVATE meshqa_geometry meshqa_curvature)
meshqa_set_warnings(meshqa_geometric)
meshqa_use_pch(meshqa_geometric)

meshqa_add_plugin(meshqa_plugin_geometric SOURCES plugin.cpp LIBRARIES meshqa_geometric meshqa_geometry)
