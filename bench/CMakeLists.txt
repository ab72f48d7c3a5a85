# Google Benchmark micro-benchmarks: every bench/*.bench.cpp becomes bench_<name>.
find_package(benchmark REQUIRED)
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.bench.cpp)
foreach(_src IN LISTS _benches)
  get_filename_component(_name ${_src} NAME)
  string(REPLACE ".bench.cpp" "" _name ${_name})
  add_executable(bench_${_name} ${_src})
  target_link_libraries(bench_${_name} PRIVATE proppant::proppant proppant_warnings benchmark::benchmark_main)
  if(TARGET proppant_openmp)
    target_link_libraries(bench_${_name} PRIVATE proppant_openmp)  # FlowParams::threads
  endif()
endforeach()
add_subdirectory(peers)
