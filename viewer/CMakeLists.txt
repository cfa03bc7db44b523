# SPDX-License-Identifier: GPL-3.0-or-later
# meshqa-viewer: the Qt 6 Widgets / OpenGL 3.3 desktop host. The only module that
# links QtWidgets, QtOpenGL and libGL; everything else stays headless.
# Built when MESHQA_BUILD_VIEWER is on (the top-level option).
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets OpenGL OpenGLWidgets)

# Widgets, panels, renderer and document model; the executable and the tests link
# it. Only three sources include the mesh type (CGAL); the QObject headers use
# mesh_fwd.h.
set(viewer_mesh_sources src/render_data.cpp src/viewer_mesh.cpp src/user_maps.cpp)
set(viewer_qt_sources
  src/app_options.cpp
  src/benchmark.cpp
  src/camera.cpp
  src/compare_view.cpp
  src/document.cpp
  src/headless.cpp
  src/job_runner.cpp
  src/legend.cpp
  src/lod_proxy.cpp
  src/main_window.cpp
  src/mesh_view.cpp
  src/metric_panel.cpp
  src/models_panel.cpp
  src/param_form.cpp
  src/save_file.cpp
  src/session.cpp
  src/session_read.cpp
  src/smoothing_panel.cpp
)
add_library(meshqa_viewer_lib STATIC ${viewer_mesh_sources} ${viewer_qt_sources})
target_include_directories(meshqa_viewer_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(meshqa_viewer_lib PUBLIC
  meshqa::core Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets TBB::tbb)
set_target_properties(meshqa_viewer_lib PROPERTIES AUTOMOC ON)
# Qt's `emit`/`signals` macros break TBB's headers, which CGAL includes.
target_compile_definitions(meshqa_viewer_lib PUBLIC QT_NO_KEYWORDS)
meshqa_set_warnings(meshqa_viewer_lib)
meshqa_use_pch(meshqa_viewer_lib)
# The precompiled header holds CGAL: only the mesh sources gain from it, the others
# would only pay for loading it.
set_property(SOURCE ${viewer_qt_sources}
  TARGET_DIRECTORY meshqa_viewer_lib PROPERTY SKIP_PRECOMPILE_HEADERS ON)

add_executable(meshqa-viewer src/main.cpp)
target_link_libraries(meshqa-viewer PRIVATE meshqa_viewer_lib)
meshqa_set_warnings(meshqa-viewer)
install(TARGETS meshqa-viewer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

if(MESHQA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
