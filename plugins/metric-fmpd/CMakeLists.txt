add_library(meshqa_fmpd STATIC fmpd.cpp)
target_include_directories(meshqa_fmpd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshqa_fmpd PUBLIC meshqa::core TBB::tbb PRIVATE meshqa_geometry)
meshqa_set_warnings(meshqa_fmpd)
meshqa_use_pch(meshqa_fmpd)

meshqa_add_plugin(meshqa_plugin_fmpd SOURCES plugin.cpp LIBRARIES meshqa_fmpd meshqa_geometry)
