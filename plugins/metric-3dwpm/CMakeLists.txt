add_library(meshqa_3dwpm STATIC wpm.cpp)
target_include_directories(meshqa_3dwpm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshqa_3dwpm PUBLIC meshqa::core TBB::tbb PRIVATE meshqa_smoothing meshqa_geometry)
meshqa_set_warnings(meshqa_3dwpm)
meshqa_use_pch(meshqa_3dwpm)

meshqa_add_plugin(meshqa_plugin_3dwpm SOURCES plugin.cpp LIBRARIES meshqa_3dwpm meshqa_geometry)
