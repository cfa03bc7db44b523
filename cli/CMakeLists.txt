# The headless `meshqa` command: no Qt, runs without a display. Statistics and
# figures (correlate, plot) run through the Python module (scipy, matplotlib).
add_library(meshqa_cli_lib STATIC arguments.cpp terminal.cpp commands.cpp experiment_commands.cpp child_job.cpp maps.cpp bench.cpp bench_load.cpp)
target_include_directories(meshqa_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshqa_cli_lib PUBLIC meshqa::core TBB::tbb nlohmann_json::nlohmann_json)
file(RELATIVE_PATH bin_to_python_packages "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}"
  "${CMAKE_INSTALL_PREFIX}/${MESHQA_PYTHON_INSTALL_DIR}")
target_compile_definitions(meshqa_cli_lib PRIVATE
  MESHQA_PYTHON="${Python3_EXECUTABLE}"
  MESHQA_BIN_TO_PYTHON_PACKAGES="${bin_to_python_packages}")
meshqa_set_warnings(meshqa_cli_lib)
meshqa_use_pch(meshqa_cli_lib)

add_executable(meshqa main.cpp allocation.cpp)
target_link_libraries(meshqa PRIVATE meshqa_cli_lib)
target_compile_definitions(meshqa PRIVATE MESHQA_VERSION="${PROJECT_VERSION}")
meshqa_set_warnings(meshqa)
install(TARGETS meshqa RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
