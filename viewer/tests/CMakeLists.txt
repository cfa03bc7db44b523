# SPDX-License-Identifier: GPL-3.0-or-later
# QtTest suites of the viewer. Run them under a display (the project's test
# command wraps ctest in xvfb-run); without one they fall back to Qt's offscreen
# platform, where the OpenGL cases skip themselves.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)

function(meshqa_viewer_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE meshqa_viewer_lib Qt6::Test)
  target_compile_definitions(${name} PRIVATE
    MESHQA_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    MESHQA_VIEWER_EXE="$<TARGET_FILE:meshqa-viewer>"
    MESHQA_CLI_EXE="$<TARGET_FILE:meshqa>")
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  meshqa_set_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endfunction()

# Colour maps, proxy, history, parameter forms, camera, jobs, options, sessions.
meshqa_viewer_test(test_viewer_units test_viewer_units.cpp test_main.h test_shapes.h)

# A pane's decisions (level of detail, colours, range, uploads) through a
# renderer that records them.
meshqa_viewer_test(test_viewer_panes test_viewer_panes.cpp test_main.h test_shapes.h)

# The whole window on the bundled meshes: dialogs, smoothing, metrics, undo,
# cancel, screenshots, and the headless command line.
meshqa_viewer_test(test_viewer_gui test_viewer_gui.cpp test_main.h)
add_dependencies(test_viewer_gui meshqa-viewer meshqa
  meshqa_plugin_laplacian meshqa_plugin_3drwpsnr meshqa_plugin_geometric meshqa_plugin_subdivision)
# The exported Python script runs against the module of this build, when there is one.
if(TARGET meshqa_python)
  add_dependencies(test_viewer_gui meshqa_python)
  target_compile_definitions(test_viewer_gui PRIVATE
    MESHQA_PYTHON_EXE="${Python3_EXECUTABLE}" MESHQA_PYTHON_PATH="${PROJECT_BINARY_DIR}/python")
endif()
