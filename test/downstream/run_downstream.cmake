# Driven by the ctest test `downstream_find_package` (see test/CMakeLists.txt):
#   cmake -DDDT_BUILD_DIR=<main build> -DDDT_DOWNSTREAM_SOURCE_DIR=<this dir> -DDDT_WORK_DIR=<scratch>
#         [-DDDT_GENERATOR=...] [-DDDT_CXX_COMPILER=...] [-DDDT_CCACHE=...] -P run_downstream.cmake
# Installs the package into a scratch prefix, builds a consumer project against it, runs it.
cmake_minimum_required(VERSION 3.19) # COMMAND_ERROR_IS_FATAL

foreach(var DDT_BUILD_DIR DDT_DOWNSTREAM_SOURCE_DIR DDT_WORK_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "${var} must be given with -D")
  endif()
endforeach()

set(prefix ${DDT_WORK_DIR}/prefix)
set(build ${DDT_WORK_DIR}/build)
# Start clean so a stale install or cache cannot hide a broken one.
file(REMOVE_RECURSE ${DDT_WORK_DIR})

message(STATUS "Installing ${DDT_BUILD_DIR} into ${prefix}")
execute_process(COMMAND ${CMAKE_COMMAND} --install ${DDT_BUILD_DIR} --prefix ${prefix}
  COMMAND_ERROR_IS_FATAL ANY)

set(configure_args -S ${DDT_DOWNSTREAM_SOURCE_DIR} -B ${build}
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
if(DDT_GENERATOR)
  list(APPEND configure_args -G ${DDT_GENERATOR})
endif()
if(DDT_CXX_COMPILER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER=${DDT_CXX_COMPILER})
endif()
if(DDT_CCACHE)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER_LAUNCHER=${DDT_CCACHE})
endif()
execute_process(COMMAND ${CMAKE_COMMAND} ${configure_args} COMMAND_ERROR_IS_FATAL ANY)

# Make sure the consumer really picked up the installed copy, not some other one.
file(STRINGS ${build}/CMakeCache.txt found_dir REGEX "^Data_dependent_triangulation_DIR:")
string(REGEX REPLACE "^[^=]*=" "" found_dir "${found_dir}")
file(REAL_PATH "${found_dir}" found_dir)
file(REAL_PATH "${prefix}" real_prefix)
string(FIND "${found_dir}" "${real_prefix}/" pos)
if(NOT pos EQUAL 0)
  message(FATAL_ERROR "find_package used '${found_dir}' instead of the package installed in '${prefix}'")
endif()

execute_process(COMMAND ${CMAKE_COMMAND} --build ${build} COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${build}/app COMMAND_ERROR_IS_FATAL ANY)
message(STATUS "downstream consumer built and ran successfully")
