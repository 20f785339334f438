# One executable per examples/*.cpp. Targets get an `example_` prefix so they cannot clash
# with benchmark or tool targets; the binaries keep the plain file name.
file(GLOB DDT_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS DDT_EXAMPLE_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(example_${name} ${source})
  set_target_properties(example_${name} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(example_${name} PRIVATE CGAL::Data_dependent_triangulation)
  # The bundled default input of the examples that read a file.
  target_compile_definitions(example_${name} PRIVATE DDT_EXAMPLE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  ddt_setup_target(example_${name})
  # In Release the examples are compiled at -O1 (with NDEBUG), as the tests are: they are for
  # reading and run on small bundled inputs (ctest: at most 0.05 s each), and the heaviest one
  # compiles in 59 s of CPU instead of 88 s at -O3 (measured 2026-12-25, g++ 12, 2-core machine).
  # Real data go through the ddt program, which stays at -O3.
  target_compile_options(example_${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  # Examples run on their bundled default input, so ctest keeps them working.
  if(DDT_BUILD_TESTS)
    add_test(NAME example_${name} COMMAND example_${name}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(example_${name} PROPERTIES LABELS example)
  endif()
endforeach()
