# meshqa: mesh processing and visual-quality metrics platform.
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.22)
project(meshqa VERSION 0.1.0 DESCRIPTION "3D mesh processing and quality metrics" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O2 rather than CMake's -O3: same speed for this code, noticeably cheaper to compile CGAL.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "" FORCE)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# One -fPIC for everything so that one precompiled header fits libraries, plugins
# and executables alike (GCC silently rejects a PCH built with other PIC flags).
add_compile_options(-fPIC)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

option(MESHQA_BUILD_TESTS "Build the test suites" ON)
option(MESHQA_PCH "Use precompiled headers for CGAL" ON)
option(MESHQA_BUILD_VIEWER "Build the Qt/OpenGL desktop viewer" ON)
option(MESHQA_BUILD_PYTHON "Build the Python module (when python3-dev, pybind11-dev and numpy are found)" ON)
# AddressSanitizer and UndefinedBehaviorSanitizer over everything built. Meant for
# a build without the viewer and the Python module (a sanitized library cannot be
# loaded into an unsanitized Python); see docs/input.md.
option(MESHQA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(MESHQA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # Known faults of the libraries' headers, not of this code (see the file).
    add_compile_options("-fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/cmake/sanitizer-ignorelist.txt")
  endif()
endif()
# libFuzzer targets (tests/fuzz) instead of their replay-only builds; needs clang
# (clang++-14 and libclang-rt-14-dev on Debian 12). Everything is instrumented for
# coverage, so that the fuzzer sees into the core library too.
option(MESHQA_FUZZ "Build the fuzz targets with libFuzzer (clang only)" OFF)
set(MESHQA_FUZZ_SECONDS 15 CACHE STRING "How long ctest runs each fuzz target when MESHQA_FUZZ is on")
if(MESHQA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MESHQA_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# The build tree mirrors the install tree, so the host finds its plugins the same
# way in both.
set(MESHQA_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/meshqa/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(MESHQA_PLUGIN_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${MESHQA_PLUGIN_INSTALL_DIR}")
file(RELATIVE_PATH MESHQA_PLUGIN_RELDIR
     "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}"
     "${CMAKE_INSTALL_PREFIX}/${MESHQA_PLUGIN_INSTALL_DIR}")
file(RELATIVE_PATH MESHQA_EXE_TO_LIB
     "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}"
     "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
file(RELATIVE_PATH MESHQA_PLUGIN_TO_LIB
     "${CMAKE_INSTALL_PREFIX}/${MESHQA_PLUGIN_INSTALL_DIR}"
     "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/${MESHQA_EXE_TO_LIB}")

# Debian's interpreter, which has numpy, pybind11 and pytest: on some machines
# another python3 comes first on PATH without them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the module and the tests")
endif()
find_package(Python3 3.8 REQUIRED COMPONENTS Interpreter)
# Debian's interpreter looks in PREFIX/lib/python3.X/dist-packages for /usr/local.
set(MESHQA_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where the meshqa Python package is installed, relative to the prefix")

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
include(CGAL_TBB_support)
include(CGAL_Eigen3_support)

include(MeshqaWarnings)
include(MeshqaPlugin)

# Every target that sees CGAL links this, so all of them see exactly the same CGAL
# macros (a precompiled header is rejected when they differ).
add_library(meshqa_cgal INTERFACE)
target_link_libraries(meshqa_cgal INTERFACE CGAL::CGAL CGAL::TBB_support CGAL::Eigen3_support)

enable_testing()

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(cli)
if(MESHQA_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(MESHQA_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()
if(MESHQA_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

include(MeshqaPackage)

# The API reference for plugin authors (`cmake --build build --target doc`), from the
# installed SDK headers; doxygen warnings fail the target.
find_program(DOXYGEN_EXECUTABLE doxygen)
if(DOXYGEN_EXECUTABLE)
  set(MESHQA_API_DOC_DIR "${PROJECT_BINARY_DIR}/doc/api")
  configure_file(docs/api/Doxyfile.in "${PROJECT_BINARY_DIR}/Doxyfile" @ONLY)
  add_custom_target(doc
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${MESHQA_API_DOC_DIR}"
    COMMAND "${DOXYGEN_EXECUTABLE}" "${PROJECT_BINARY_DIR}/Doxyfile"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    COMMENT "API reference: ${MESHQA_API_DOC_DIR}/html/index.html"
    VERBATIM)
endif()
