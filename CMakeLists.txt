cmake_minimum_required(VERSION 3.16)
project(Data_dependent_triangulation VERSION 0.1.0 LANGUAGES CXX)

# CGAL code is unusably slow unoptimised, so default to Release (single-config generators only).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Debug Release RelWithDebInfo MinSizeRel)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(DDT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DDT_BUILD_TOOLS "Build the ddt command-line tool" ON)
option(DDT_BUILD_EXAMPLES "Build the examples" ON)
option(DDT_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
# Cheaper cold builds (CI) at the price of recompiling a whole batch when one file changes.
option(DDT_UNITY_BUILD "Compile ddt_tests and ddt in unity batches" OFF)
option(DDT_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
# A sanitized extension module would need the sanitizer runtime preloaded into the interpreter.
if(DDT_SANITIZE)
  set(_ddt_python_default OFF)
else()
  set(_ddt_python_default ON)
endif()
option(DDT_BUILD_PYTHON "Build the Python module ddt (needs pybind11-dev and python3-dev)"
       ${_ddt_python_default})
find_package(benchmark QUIET)
if(benchmark_FOUND)
  set(_ddt_have_benchmark ON)
else()
  set(_ddt_have_benchmark OFF)
endif()
option(DDT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${_ddt_have_benchmark})
if(DDT_BUILD_BENCHMARKS AND NOT benchmark_FOUND)
  message(FATAL_ERROR "DDT_BUILD_BENCHMARKS=ON but Google Benchmark was not found (libbenchmark-dev)")
endif()

# ccache speeds up rebuilds; the sloppiness settings let it cache translation units that use
# CMake's precompiled headers (otherwise it silently falls back to uncached compiles). BASEDIR and
# NOHASHDIR make paths relative to the source tree, so that two clones (a work tree and CI's fresh
# clone) share the entries of targets without a precompiled header (a .gch holds absolute paths);
# debug information may then name the other clone's paths.
find_program(DDT_CCACHE ccache)
if(DDT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER
      ${CMAKE_COMMAND} -E env
      "CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime"
      "CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}" CCACHE_NOHASHDIR=true
      ${DDT_CCACHE})
endif()

# Global on purpose: sanitizers must be applied to every object and link in the build.
# UBSan's vptr, alignment, null and object-size checks are left out: AddressSanitizer already
# reports null dereferences and out-of-bounds accesses, and the package does no type punning and no
# dynamic casts of its own. They cost a third of the compile time of the heaviest translation unit
# (the ddt tool's unity batch at -O1: 211 s of CPU with them, 141 s without, measured 2026-12-25).
if(DDT_SANITIZE)
  set(_ddt_san -fsanitize=address,undefined -fno-sanitize=vptr,alignment,null,object-size
    -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${_ddt_san})
  add_link_options(${_ddt_san})
endif()

find_package(CGAL REQUIRED)
# CGAL_Eigen3_support only defines its target when Eigen3 has already been found.
find_package(Eigen3 3.1.0 QUIET)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "Eigen3 >= 3.1 is required but was not found (install libeigen3-dev)")
endif()
# oneTBB runs the parallel paths (CGAL's Parallel_tag convention; CGAL_LINKED_WITH_TBB). The
# library stays usable without it (sequential only); our own programs and tests link it when found.
find_package(TBB QUIET)
include(CGAL_TBB_support)
if(TARGET CGAL::TBB_support)
  set(DDT_HAVE_TBB ON)
else()
  set(DDT_HAVE_TBB OFF)
  message(STATUS "oneTBB not found (libtbb-dev): parallel code paths are not built")
endif()
# METIS orders the sparse solves of the meshless and mesh parameterizations by nested dissection
# (CGAL_METIS_ENABLED; internal/Nested_dissection_lu.h): on 10^6 samples the meshless stage took
# 72 s instead of 98 s and the mesh parameterization 32 s instead of 74 s
# (benchmark/results/reconstruct_scale.md). Optional like oneTBB: without it those solves keep
# COLAMD and BiCGSTAB.
find_package(METIS QUIET)
include(CGAL_METIS_support)
if(TARGET CGAL::METIS_support)
  set(DDT_HAVE_METIS ON)
else()
  set(DDT_HAVE_METIS OFF)
  message(STATUS "METIS not found (libmetis-dev): the parameterizations solve without nested dissection")
endif()

# The header-only package itself.
add_library(Data_dependent_triangulation INTERFACE)
add_library(CGAL::Data_dependent_triangulation ALIAS Data_dependent_triangulation)
include(GNUInstallDirs)
target_include_directories(Data_dependent_triangulation INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(Data_dependent_triangulation INTERFACE cxx_std_17)
target_link_libraries(Data_dependent_triangulation INTERFACE CGAL::CGAL CGAL::Eigen3_support)

# Warnings for our own targets only; deliberately not part of the exported interface.
function(ddt_setup_target target)
  if(DDT_HAVE_METIS)
    target_link_libraries(${target} PRIVATE CGAL::METIS_support)
  endif()
  if(DDT_HAVE_TBB)
    target_link_libraries(${target} PRIVATE CGAL::TBB_support)
    # CGAL's TBB code includes <boost/bind.hpp>, which otherwise prints a deprecation note in
    # every translation unit.
    target_compile_definitions(${target} PRIVATE BOOST_BIND_GLOBAL_PLACEHOLDERS)
  endif()
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra)
    if(DDT_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      # GCC 12 reports false maybe-uninitialized warnings inside Boost's optional under ASan.
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
  endif()
endfunction()

# Installation + relocatable package config for find_package(Data_dependent_triangulation).
include(CMakePackageConfigHelpers)
set(DDT_CONFIG_DIR lib/cmake/Data_dependent_triangulation)
install(TARGETS Data_dependent_triangulation EXPORT Data_dependent_triangulationTargets)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/include/CGAL)
  install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
install(EXPORT Data_dependent_triangulationTargets
  NAMESPACE CGAL::
  DESTINATION ${DDT_CONFIG_DIR})
configure_package_config_file(cmake/Data_dependent_triangulationConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Data_dependent_triangulationConfig.cmake
  INSTALL_DESTINATION ${DDT_CONFIG_DIR})
# Header-only: the installed package is usable regardless of the consumer's architecture.
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/Data_dependent_triangulationConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/Data_dependent_triangulationConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/Data_dependent_triangulationConfigVersion.cmake
  DESTINATION ${DDT_CONFIG_DIR})

if(DDT_BUILD_TESTS)
  enable_testing()
endif()

# Instantiations that our own programs share (the tool, the Python module, the tests), compiled
# once instead of in each of them; see instantiations/. Not part of the header-only package.
if(DDT_BUILD_TOOLS OR DDT_BUILD_TESTS OR DDT_BUILD_PYTHON)
  add_library(ddt_instantiations STATIC instantiations/reconstruct_surface_from_points_epick.cpp)
  target_include_directories(ddt_instantiations PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/instantiations)
  target_link_libraries(ddt_instantiations PUBLIC CGAL::Data_dependent_triangulation)
  set_target_properties(ddt_instantiations PROPERTIES POSITION_INDEPENDENT_CODE ON)
  ddt_setup_target(ddt_instantiations)
endif()

# Optional parts; each may not have been written yet. tools/ddt comes first so that the test
# directory can see the `ddt` target.
function(ddt_add_optional_subdirectory enabled dir)
  if(${enabled} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endfunction()
ddt_add_optional_subdirectory(DDT_BUILD_TOOLS tools/ddt)
ddt_add_optional_subdirectory(DDT_BUILD_TESTS test)
ddt_add_optional_subdirectory(DDT_BUILD_EXAMPLES examples)
ddt_add_optional_subdirectory(DDT_BUILD_BENCHMARKS benchmark)
ddt_add_optional_subdirectory(DDT_BUILD_FUZZERS fuzz)
ddt_add_optional_subdirectory(DDT_BUILD_PYTHON python)

# User and reference manual (`cmake --build build --target doc`: build/doc/html/index.html; fails if
# Doxygen warns). Formulas use Debian's MathJax 2 (libjs-mathjax), linked as html/mathjax so that
# the pages work offline; without it, the MathJax 2 CDN. Graphviz's dot draws the class diagrams.
find_package(Doxygen QUIET OPTIONAL_COMPONENTS dot)
if(DOXYGEN_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/doc/Doxyfile.in)
  find_path(DDT_MATHJAX_DIR MathJax.js PATHS /usr/share/javascript/mathjax /usr/share/mathjax
    NO_DEFAULT_PATH DOC "MathJax 2 (libjs-mathjax) for the formulas of the manual")
  set(_ddt_doc_html ${CMAKE_CURRENT_BINARY_DIR}/doc/html)
  if(DDT_MATHJAX_DIR)
    set(DDT_MATHJAX_RELPATH mathjax)
    set(_ddt_link_mathjax COMMAND ${CMAKE_COMMAND} -E make_directory ${_ddt_doc_html}
      COMMAND ${CMAKE_COMMAND} -E create_symlink ${DDT_MATHJAX_DIR} ${_ddt_doc_html}/mathjax)
  else()
    message(STATUS "MathJax not found (apt-get install libjs-mathjax): the manual's formulas "
      "will load MathJax from its CDN")
    set(DDT_MATHJAX_RELPATH https://cdn.jsdelivr.net/npm/mathjax@2)
    set(_ddt_link_mathjax)
  endif()
  if(Doxygen_dot_FOUND)
    set(DDT_DOXYGEN_HAVE_DOT YES)
    get_filename_component(DDT_DOXYGEN_DOT_PATH ${DOXYGEN_DOT_EXECUTABLE} DIRECTORY)
  else()
    set(DDT_DOXYGEN_HAVE_DOT NO)
    set(DDT_DOXYGEN_DOT_PATH "")
  endif()
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/doc/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(doc
    ${_ddt_link_mathjax}
    COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    COMMENT "Generating the user and reference manual with Doxygen (doc/html/index.html)"
    VERBATIM)
endif()
