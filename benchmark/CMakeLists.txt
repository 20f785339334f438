# One Google Benchmark executable per benchmark/*.cpp (built, never run by ctest).
# Targets get a `benchmark_` prefix to avoid clashes; binaries keep the plain file name.
file(GLOB DDT_BENCHMARK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS DDT_BENCHMARK_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(benchmark_${name} ${source})
  set_target_properties(benchmark_${name} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(benchmark_${name} PRIVATE CGAL::Data_dependent_triangulation benchmark::benchmark)
  ddt_setup_target(benchmark_${name})
endforeach()

# The C++ side of the studies (benchmark/run_studies.py drives it; not a Google Benchmark).
add_subdirectory(studies)
