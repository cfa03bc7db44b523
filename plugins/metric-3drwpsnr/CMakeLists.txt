add_library(meshqa_3drwpsnr STATIC rwpsnr.cpp pairwise_kernel.cpp)
target_include_directories(meshqa_3drwpsnr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshqa_3drwpsnr PUBLIC meshqa::core TBB::tbb)
meshqa_set_warnings(meshqa_3drwpsnr)
meshqa_use_pch(meshqa_3drwpsnr)

meshqa_add_plugin(meshqa_plugin_3drwpsnr SOURCES plugin.cpp LIBRARIES meshqa_3drwpsnr)
# The exact pairwise mean is a sqrt per pair of vertices. Without errno to set the
# compiler turns them into vector instructions; without contraction into FMA every
# instruction set gives the same sums. Its flags differ from the shared header's.
set_source_files_properties(pairwise_kernel.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off" SKIP_PRECOMPILE_HEADERS ON)
