find_package(GTest REQUIRED)
include(GoogleTest)

# All test sources go into one executable: CGAL headers are expensive, so compile them once (PCH).
file(GLOB DDT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The tests CI runs under the sanitizers (DDT_SANITIZER_SUBSET, with DDT_SANITIZE): everything that
# goes through the ddt program (hostile files and options, every command and output), and the
# library's tests on degenerate and extreme input (needles, ties, NaN and inf queries, flips on
# adversarial data). The sanitizers look for memory errors and undefined behaviour in our code; the
# other files mostly repeat the same code over more kernels and number types, and the whole suite
# under the sanitizers (scripts/run_tests.sh --sanitize) is part of the checks before a change.
set(DDT_SANITIZER_TEST_FILES test_ddt_cli test_hostile_input_cli test_reconstruct_cli
    test_reconstruct_scale test_threads_cli test_finite_results test_flipper test_point_location)
option(DDT_SANITIZER_SUBSET "Build only the tests that CI runs under the sanitizers" OFF)
if(DDT_SANITIZER_SUBSET)
  list(TRANSFORM DDT_SANITIZER_TEST_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  list(TRANSFORM DDT_SANITIZER_TEST_FILES APPEND .cpp)
  set(DDT_TEST_SOURCES ${DDT_SANITIZER_TEST_FILES})
endif()
if(DDT_TEST_SOURCES)
  add_executable(ddt_tests ${DDT_TEST_SOURCES})
  target_link_libraries(ddt_tests PRIVATE CGAL::Data_dependent_triangulation ddt_instantiations
    GTest::gtest_main)
  target_precompile_headers(ddt_tests PRIVATE test_pch.h)
  # In Release the tests are compiled at -O1 (still with NDEBUG): their heaviest batch took 95 s of
  # CPU instead of 170 s at -O3 (measured 2026-12-24, 2-core machine). The product's builds stay at
  # -O3: the ddt program and the Python module, which the CLI and Python tests run.
  target_compile_options(ddt_tests PRIVATE $<$<CONFIG:Release>:-O1>)
  # Under the sanitizers the test files themselves are compiled at -O0: half the compile time of
  # -O1 for the heaviest batch (measured 2026-12-24); the program they drive stays at -O1.
  if(DDT_SANITIZE)
    target_compile_options(ddt_tests PRIVATE -O0)
  endif()
  # DDT_UNITY_BUILD: the CGAL instantiations that test files share are generated and optimised
  # once per batch instead of once per file. Four files per batch still gives two cores enough
  # batches; each file keeps its helpers in a namespace of its own so that batches cannot clash.
  set_target_properties(ddt_tests PROPERTIES UNITY_BUILD ${DDT_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 4)
  target_compile_definitions(ddt_tests PRIVATE DDT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    DDT_VERSION="${PROJECT_VERSION}")
  ddt_setup_target(ddt_tests)

  # Tests that drive the CLI find it through DDT_EXE (absent when tools are not built).
  set(_ddt_test_env "DDT_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(TARGET ddt)
    list(APPEND _ddt_test_env "DDT_EXE=$<TARGET_FILE:ddt>")
  endif()
  gtest_discover_tests(ddt_tests DISCOVERY_TIMEOUT 60)
  # Not via gtest_discover_tests(PROPERTIES ENVIRONMENT ...): CMake 3.25 splits that list, turning
  # the second variable into a bogus property. Instead set it on the discovered tests (listed in
  # ddt_tests_TESTS) from a ctest include file that runs after gtest's own.
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/ddt_tests_environment.cmake CONTENT
    "foreach(test IN LISTS ddt_tests_TESTS)
  set_tests_properties(\"\${test}\" PROPERTIES ENVIRONMENT [==[${_ddt_test_env}]==])
endforeach()
")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
    ${CMAKE_CURRENT_BINARY_DIR}/ddt_tests_environment.cmake)
else()
  message(STATUS "test/: no *.cpp files yet, ddt_tests not built")
endif()

# Checks that the *installed* package works for a consumer using find_package(). Not in the
# sanitizer subset: the consumer is built with its own flags, so there it would repeat the Release
# run's test (36 s of the subset's 151 s of tests).
if(NOT DDT_SANITIZER_SUBSET)
  add_test(NAME downstream_find_package
    COMMAND ${CMAKE_COMMAND}
      -DDDT_BUILD_DIR=${PROJECT_BINARY_DIR}
      -DDDT_DOWNSTREAM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
      -DDDT_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream
      -DDDT_GENERATOR=${CMAKE_GENERATOR}
      -DDDT_CXX_COMPILER=${CMAKE_CXX_COMPILER}
      -DDDT_CCACHE=${DDT_CCACHE}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run_downstream.cmake)
  # COST: the second longest test (about 29 s in CI), started early (see studies_quick's).
  set_tests_properties(downstream_find_package PROPERTIES TIMEOUT 900 LABELS downstream COST 500)
endif()

# Independent implementation of the same element (matplotlib's reduced HCT), same data and
# triangulation: agreement to round-off. Exit 77 = matplotlib absent (reported as skipped).
# Debian's python3 is the one with python3-matplotlib (a pyenv python may come first on PATH).
find_program(DDT_PEER_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DDT_PEER_PYTHON)
  find_program(DDT_PEER_PYTHON python3)
endif()
if(TARGET ddt AND DDT_PEER_PYTHON)
  add_test(NAME cross_check_matplotlib
    COMMAND ${DDT_PEER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/peers/cross_check_matplotlib.py
      $<TARGET_FILE:ddt> ${PROJECT_SOURCE_DIR}/data/franke_100.csv
      ${CMAKE_CURRENT_BINARY_DIR}/cross_check_matplotlib)
  set_tests_properties(cross_check_matplotlib PROPERTIES SKIP_RETURN_CODE 77 LABELS peers)
  # The Renka-Brown harness's CT with exact gradients (sets 2 and 5, F1..F10, matplotlib's
  # diagonals in the cocircular cells): values, error figures and energy against matplotlib.
  add_test(NAME cross_check_renka_brown
    COMMAND ${DDT_PEER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/peers/cross_check_renka_brown.py
      $<TARGET_FILE:ddt> ${CMAKE_CURRENT_BINARY_DIR}/cross_check_renka_brown)
  set_tests_properties(cross_check_renka_brown PROPERTIES SKIP_RETURN_CODE 77 LABELS peers)
endif()
