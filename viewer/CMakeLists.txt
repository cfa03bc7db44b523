# SPDX-License-Identifier: GPL-3.0-or-later
# meshqa-viewer: the Qt 6 Widgets / OpenGL 3.3 desktop host. The only module that
# links QtWidgets, QtOpenGL and libGL; everything else stays headless.
# Built when MESHQA_BUILD_VIEWER is on (the top-level option).
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets OpenGL OpenGLWidgets)

# Widgets, panels, renderer and document model, one folder each: app (the window,
# jobs, command line), document (models, versions, results, scalar fields,
# sessions), render (GL, LOD, camera, colour maps), panels (the docks). The
# executable and the tests link the library. Only the sources that include the mesh
# type (CGAL) use the precompiled header; the QObject headers use mesh_fwd.h.
set(viewer_mesh_sources src/render/mesh_arrays.cpp src/document/viewer_mesh.cpp src/document/user_maps.cpp)
set(viewer_qt_sources
  src/app/app_options.cpp
  src/app/benchmark.cpp
  src/app/benchmark_live.cpp
  src/app/file_actions.cpp
  src/app/headless.cpp
  src/app/job_runner.cpp
  src/app/live_preview.cpp
  src/app/main_window.cpp
  src/app/pane_contents.cpp
  src/app/plugin_actions.cpp
  src/app/view_menus.cpp
  src/document/document.cpp
  src/document/history_export.cpp
  src/document/result_cache.cpp
  src/document/save_file.cpp
  src/document/scalar_field.cpp
  src/document/session.cpp
  src/document/session_read.cpp
  src/panels/metric_panel.cpp
  src/panels/models_panel.cpp
  src/panels/param_form.cpp
  src/panels/pick_panel.cpp
  src/panels/smoothing_panel.cpp
  src/render/camera.cpp
  src/render/compare_view.cpp
  src/render/gl_mesh_renderer.cpp
  src/render/gl_support.cpp
  src/render/legend.cpp
  src/render/lod_proxy.cpp
  src/render/mesh_shaders.cpp
  src/render/mesh_view.cpp
  src/render/mesh_view_export.cpp
  src/render/picking.cpp
  src/render/render_data.cpp
)
add_library(meshqa_viewer_lib STATIC ${viewer_mesh_sources} ${viewer_qt_sources})
target_include_directories(meshqa_viewer_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(meshqa_viewer_lib PUBLIC
  meshqa::core Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets TBB::tbb)
set_target_properties(meshqa_viewer_lib PROPERTIES AUTOMOC ON)
# Qt's `emit`/`signals` macros break TBB's headers, which CGAL includes.
target_compile_definitions(meshqa_viewer_lib PUBLIC QT_NO_KEYWORDS)
# The interpreter the Python module is built for: an exported script names it, as
# `meshqa plot` does (another python3 may come first on PATH without numpy).
target_compile_definitions(meshqa_viewer_lib PRIVATE MESHQA_PYTHON="${Python3_EXECUTABLE}")
meshqa_set_warnings(meshqa_viewer_lib)
meshqa_use_pch(meshqa_viewer_lib)
# The precompiled header holds CGAL: only the mesh sources gain from it, the others
# would only pay for loading it.
set_property(SOURCE ${viewer_qt_sources}
  TARGET_DIRECTORY meshqa_viewer_lib PROPERTY SKIP_PRECOMPILE_HEADERS ON)

add_executable(meshqa-viewer src/app/main.cpp)
target_link_libraries(meshqa-viewer PRIVATE meshqa_viewer_lib)
meshqa_set_warnings(meshqa-viewer)
install(TARGETS meshqa-viewer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

if(MESHQA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
