# The Python module `ddt` (pybind11): the package directory <build>/python/ddt holds __init__.py
# and the extension _ddt, so that `PYTHONPATH=<build>/python python3 -c "import ddt"` works from
# the build tree. The tests are pytest files, run by ctest with the same interpreter.
# Debian's python3 is the one with python3-numpy, -scipy and -pytest (a pyenv python may come
# first on PATH); the module is built for the interpreter that runs it.
if(NOT Python_EXECUTABLE)
  find_program(DDT_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(DDT_DEBIAN_PYTHON)
    set(Python_EXECUTABLE ${DDT_DEBIAN_PYTHON})
  endif()
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "python: pybind11 (pybind11-dev) or the Python headers (python3-dev) not found: "
                 "the ddt Python module is not built")
  return()
endif()

set(DDT_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/ddt)
pybind11_add_module(_ddt MODULE NO_EXTRAS
  src/ddt_module.cpp src/Planar_fit.cpp src/Planar_samples.cpp src/Reconstruction.cpp
  src/Surface_fit.cpp)
target_link_libraries(_ddt PRIVATE CGAL::Data_dependent_triangulation ddt_instantiations)
ddt_setup_target(_ddt)
target_compile_definitions(_ddt PRIVATE DDT_VERSION="${PROJECT_VERSION}")
# DDT_UNITY_BUILD: the five sources in one translation unit share pybind11's, CGAL's and the
# triangulation's instantiations: 90 s of CPU to compile instead of about 150 s in five (measured
# 2026-12-25, Release, g++ 12, the 2-core machine), 3.4 GB at its peak.
set_target_properties(_ddt PROPERTIES UNITY_BUILD ${DDT_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 0)
set_target_properties(_ddt PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DDT_PYTHON_PACKAGE_DIR})
# the pure-Python part, copied next to the extension whenever it changes
file(GLOB DDT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ddt/*.py)
set(_ddt_python_copies)
foreach(source ${DDT_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${DDT_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy ${source} ${DDT_PYTHON_PACKAGE_DIR}/${name}
    DEPENDS ${source} VERBATIM)
  list(APPEND _ddt_python_copies ${DDT_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(ddt_python_package ALL DEPENDS ${_ddt_python_copies})

if(DDT_BUILD_TESTS)
  add_test(NAME python_tests
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(_ddt_python_test_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  if(TARGET ddt) # the tests compare with the ddt program where it is built
    list(APPEND _ddt_python_test_env "DDT_EXE=$<TARGET_FILE:ddt>")
  endif()
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT "${_ddt_python_test_env}" TIMEOUT 600)
endif()
