add_library(meshqa_3drwpsnr STATIC rwpsnr.cpp pairwise_kernel.cpp)
target_include_directories(meshqa_3drwpsnr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshqa_3drwpsnr PUBLIC meshqa::core TBB::tbb)
meshqa_set_warnings(meshqa_3drwpsnr)
meshqa_use_pch(meshqa_3drwpsnr)

meshqa_add_plugin(meshqa_plugin_3drwpsnr SOURCES plugin.cpp LIBRARIES meshqa_3drwpsnr)
# The kernel of the exact pairwise mean: without contraction into FMA its scalar
# tail rounds as the vector lanes do on every target. Its flags differ from the
# precompiled header's, so it is built without it.
set_source_files_properties(pairwise_kernel.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off" SKIP_PRECOMPILE_HEADERS ON)
