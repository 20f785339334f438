# The `ddt` command-line tool; the binary goes to <build>/bin so scripts can find it easily.
file(GLOB DDT_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT DDT_TOOL_SOURCES)
  message(STATUS "tools/ddt: no *.cpp files yet, ddt not built")
  return()
endif()

# The options are declared with Boost.Program_options (options.h).
find_package(Boost REQUIRED COMPONENTS program_options)

add_executable(ddt ${DDT_TOOL_SOURCES})
target_link_libraries(ddt PRIVATE CGAL::Data_dependent_triangulation ddt_instantiations
                      Boost::program_options)
# DDT_UNITY_BUILD: every file but reconstruct shares one translation unit (and their
# instantiations); reconstruct, the most expensive file, compiles in parallel on its own. The
# precompiled header pays only for many translation units: with these two it is about even (g++ 12,
# Release, measured 2026-12-25: 15 s of CPU to build it, 8 s saved on the fit file, 64.6 s against
# 72.6 s), so the unity build goes without it.
if(NOT DDT_UNITY_BUILD)
  target_precompile_headers(ddt PRIVATE ddt_pch.h)
endif()
set_target_properties(ddt PROPERTIES UNITY_BUILD ${DDT_UNITY_BUILD} UNITY_BUILD_MODE GROUP)
foreach(source ${DDT_TOOL_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  if(name STREQUAL "reconstruct")
    set_source_files_properties(${source} PROPERTIES UNITY_GROUP reconstruct)
  else()
    set_source_files_properties(${source} PROPERTIES UNITY_GROUP fit)
  endif()
endforeach()
set_target_properties(ddt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
ddt_setup_target(ddt)
target_compile_definitions(ddt PRIVATE DDT_VERSION="${PROJECT_VERSION}")
install(TARGETS ddt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
