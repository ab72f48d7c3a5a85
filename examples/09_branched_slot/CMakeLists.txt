proppant_add_example(09_branched_slot SOURCES main.cpp
                     TEST_ARGS --beta 0.2 --re-s 1000 --cells-per-diameter 2 --t-end 0.01 --no-plot)
if(TARGET proppant::mpi)
  target_link_libraries(example_09_branched_slot PRIVATE proppant::mpi)
endif()
# The turbulent slot's flow field where a reference exists (the periodic channel at Re_tau 180
# against MKM 1999, and at the slot's Re_s; docs/turbulence.md). A check driver, not an example.
add_executable(example_09_turbulent_channel_check turbulent_channel_check.cpp)
target_link_libraries(example_09_turbulent_channel_check PRIVATE proppant::proppant proppant_warnings)
target_compile_definitions(example_09_turbulent_channel_check PRIVATE PROPPANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
proppant_add_usage_test(09_branched_slot 2 "option --figure: '6.99' is not valid; expected one of 6.3" --figure 6.99)
proppant_add_usage_test(09_branched_slot 2 "option --re-s" --re-s 20000)
proppant_add_usage_test(09_branched_slot 2 "option --re-s: .* with --rheology power-law" --re-s 4000 --rheology power-law)
if(PROPPANT_BUILD_TESTS)
  # A turbulent run (Re_s 4000: the k-epsilon slot and the turbulent inlet) at 2 cells/d for 5 ms.
  add_test(NAME "example:09_branched_slot:turbulent Re_s 4000"
           COMMAND example_09_branched_slot --beta 0.2 --re-s 4000 --cells-per-diameter 2 --t-end 0.005 --no-plot
                   --out ${PROPPANT_EXAMPLE_OUTPUT_DIR}/09_branched_slot_turbulent)
endif()
proppant_add_usage_test(09_branched_slot 2 "option --rheology" --rheology bingham)
if(PROPPANT_BUILD_TESTS)
  set(_out ${PROPPANT_EXAMPLE_OUTPUT_DIR}/09_branched_slot_figure)
  set(_tiny --figure tiny --cells-per-diameter 2 --t-end 0.004 --no-plot)
  add_test(NAME "example:09_branched_slot:figure tiny, 2 processes"
           COMMAND example_09_branched_slot ${_tiny} --jobs 2 --out ${_out}/procs2)
  set_tests_properties("example:09_branched_slot:figure tiny, 2 processes" PROPERTIES FIXTURES_SETUP ex09_procs2
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  # The tiny run's flow bookkeeping closes (inlet + inflow through the mask's solid faces = outlets).
  set_tests_properties("example:09_branched_slot" PROPERTIES FIXTURES_SETUP ex09_tiny)
  add_test(NAME "example:09_branched_slot:flow bookkeeping closes"
           COMMAND ${CMAKE_COMMAND} -DCSV=${PROPPANT_EXAMPLE_OUTPUT_DIR}/09_branched_slot/flow_split.csv -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_flow_split.cmake)
  set_tests_properties("example:09_branched_slot:flow bookkeeping closes" PROPERTIES FIXTURES_REQUIRED ex09_tiny)
  # Figure 6.7's sweep returns one row per counter-1 crossing (a variable number per case).
  add_test(NAME "example:09_branched_slot:figure 6.7, counter-1 crossings"
           COMMAND example_09_branched_slot --figure 6.7 --cells-per-diameter 2 --t-end 0.02 --no-plot
                   --out ${_out}/fig67)
  set_tests_properties("example:09_branched_slot:figure 6.7, counter-1 crossings" PROPERTIES
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  if(TARGET proppant::mpi)
    # Configured with MPI: the mpirun run must exist and pass (a missing mpiexec fails here, loudly).
    if(NOT MPIEXEC_EXECUTABLE)
      # cmake -E false: a test that fails, naming why, instead of a silent skip.
      add_test(NAME "example:09_branched_slot:figure tiny, mpiexec -n 2" COMMAND ${CMAKE_COMMAND} -E false)
      message(WARNING "proppant: MPI was found but mpiexec was not: the example 09 MPI sweep test will fail")
    else()
      set(_mpiexec ${MPIEXEC_EXECUTABLE} ${MPIEXEC_PREFLAGS})
      execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE _v ERROR_QUIET)
      if(_v MATCHES "Open MPI|OpenRTE")
        list(APPEND _mpiexec --oversubscribe)
      endif()
      add_test(NAME "example:09_branched_slot:figure tiny, mpiexec -n 2"
               COMMAND ${_mpiexec} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:example_09_branched_slot> ${_tiny}
                       --out ${_out}/mpi2)
    endif()
    set_tests_properties("example:09_branched_slot:figure tiny, mpiexec -n 2" PROPERTIES FIXTURES_SETUP ex09_mpi2
                         ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
    add_test(NAME "example:09_branched_slot:figure tiny, mpiexec CSV is byte-identical to the 2-process CSV"
             COMMAND ${CMAKE_COMMAND} -E compare_files ${_out}/procs2/figure_tiny.csv ${_out}/mpi2/figure_tiny.csv)
    set_tests_properties("example:09_branched_slot:figure tiny, mpiexec CSV is byte-identical to the 2-process CSV"
                         PROPERTIES FIXTURES_REQUIRED "ex09_procs2;ex09_mpi2")
  endif()
endif()
