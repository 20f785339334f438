# ddt_study: the C++ side of benchmark/run_studies.py. It reuses the ddt tool's CSV and JSON
# readers and writers (header-only, in tools/ddt).
add_executable(ddt_study ddt_study.cpp study_accuracy.cpp study_robustness.cpp
  study_performance.cpp)
target_include_directories(ddt_study PRIVATE ${PROJECT_SOURCE_DIR}/tools/ddt)
target_link_libraries(ddt_study PRIVATE CGAL::Data_dependent_triangulation)
# DDT_UNITY_BUILD: the four study files share their CGAL instantiations in one translation unit,
# without the precompiled header, which only helps separate files (with the one unity file: 28 s to
# build it, 5 s saved; g++ 12, Release, measured 2026-12-25).
set_target_properties(ddt_study PROPERTIES UNITY_BUILD ${DDT_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 4)
if(NOT DDT_UNITY_BUILD)
  target_precompile_headers(ddt_study PRIVATE study_pch.h)
endif()
set_target_properties(ddt_study PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
ddt_setup_target(ddt_study)

# The quick mode of the studies as a smoke test (not a timing test): it fails when a study
# crashes or one of the driver's checks fails; 77 = numpy or matplotlib absent (skipped).
if(DDT_BUILD_TESTS AND TARGET ddt AND DDT_PEER_PYTHON)
  add_test(NAME studies_quick
    COMMAND ${DDT_PEER_PYTHON} ${PROJECT_SOURCE_DIR}/benchmark/run_studies.py --quick
      --out ${CMAKE_BINARY_DIR}/study-quick --study-exe $<TARGET_FILE:ddt_study>
      --ddt $<TARGET_FILE:ddt>)
  # COST: the longest test (about 58 s in CI); ctest starts the costliest first when it has no
  # timings of earlier runs (a fresh clone), instead of last by its number.
  set_tests_properties(studies_quick PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS studies
    ENVIRONMENT MPLBACKEND=Agg COST 1000)
endif()
