# The sweep runner (include/proppant/io/sweep.hpp, mpi_sweep.hpp) run the way studies run it:
# the toy driver serially, in worker processes and (with MPI) under mpiexec; the gathered CSVs
# must be byte-identical; a failing case and bad arguments must be reported.
add_executable(sweep_driver sweep_driver.cpp)
target_include_directories(sweep_driver PRIVATE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(sweep_driver PRIVATE proppant::proppant proppant_warnings)

set(_d ${PROPPANT_TEST_OUTPUT_DIR}/sweep)
set(_toy --cases 24 --samples 20000)
set(_check ${CMAKE_CURRENT_SOURCE_DIR}/sweep_check.cmake)

function(proppant_sweep_run name fixture out)
  add_test(NAME "io: sweep, ${name}" COMMAND ${ARGN} ${_toy} --out ${_d}/${out})
  set_tests_properties("io: sweep, ${name}" PROPERTIES FIXTURES_SETUP ${fixture}
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  if(NOT fixture STREQUAL "sweep_serial")
    add_test(NAME "io: sweep, ${name} CSV is byte-identical to the serial CSV"
             COMMAND ${CMAKE_COMMAND} -E compare_files ${_d}/serial/sweep.csv ${_d}/${out}/sweep.csv)
    set_tests_properties("io: sweep, ${name} CSV is byte-identical to the serial CSV" PROPERTIES
                         FIXTURES_REQUIRED "sweep_serial;${fixture}")
  endif()
endfunction()

# A checked run: proppant_sweep_check(NAME RC OUTPUT-REGEX [ERRFILE file regex] [CSV file lines] CMD ...)
function(proppant_sweep_check name rc regex)
  cmake_parse_arguments(PARSE_ARGV 3 A "" "" "ERRFILE;CSV;CMD")
  string(REPLACE ";" "|" _cmd "${A_CMD}")
  set(_extra)
  if(A_ERRFILE)
    list(GET A_ERRFILE 0 _f)
    list(GET A_ERRFILE 1 _r)
    list(APPEND _extra -DERRFILE=${_f} "-DERRFILE_REGEX=${_r}")
  endif()
  if(A_CSV)
    list(GET A_CSV 0 _f)
    list(GET A_CSV 1 _n)
    list(APPEND _extra -DCSV=${_f} -DLINES=${_n})
  endif()
  add_test(NAME "io: sweep, ${name}"
           COMMAND ${CMAKE_COMMAND} "-DCMD=${_cmd}" -DRC=${rc} "-DOUTPUT=${regex}" ${_extra} -P ${_check})
  set_tests_properties("io: sweep, ${name}" PROPERTIES
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endfunction()

proppant_sweep_run("serial" sweep_serial serial $<TARGET_FILE:sweep_driver>)
proppant_sweep_run("2 processes" sweep_procs2 procs2 $<TARGET_FILE:sweep_driver> --jobs 2)
proppant_sweep_run("3 processes" sweep_procs3 procs3 $<TARGET_FILE:sweep_driver> --jobs 3)

# Two sweeps in one program (an example's --all): each worker runs its share of the right one.
add_test(NAME "io: sweep, 2 sweeps serial" COMMAND sweep_driver ${_toy} --sweeps 2 --out ${_d}/two1)
add_test(NAME "io: sweep, 2 sweeps in 2 processes" COMMAND sweep_driver ${_toy} --sweeps 2 --jobs 2 --out ${_d}/two2)
set_tests_properties("io: sweep, 2 sweeps serial" PROPERTIES FIXTURES_SETUP sweep_two1)
set_tests_properties("io: sweep, 2 sweeps in 2 processes" PROPERTIES FIXTURES_SETUP sweep_two2)
foreach(_s 0 1)
  add_test(NAME "io: sweep, 2 sweeps in 2 processes: sweep ${_s} CSV is byte-identical to the serial CSV"
           COMMAND ${CMAKE_COMMAND} -E compare_files ${_d}/two1/sweep_${_s}.csv ${_d}/two2/sweep_${_s}.csv)
  set_tests_properties("io: sweep, 2 sweeps in 2 processes: sweep ${_s} CSV is byte-identical to the serial CSV"
                       PROPERTIES FIXTURES_REQUIRED "sweep_two1;sweep_two2")
endforeach()

# Case 5 throws: listed with its index and message, its row missing (1 header + 23 rows), status 1.
foreach(_jobs 1 2)
  proppant_sweep_check("failing case is reported (${_jobs} processes)" nonzero "case 5: toy case: c out of range"
                       ERRFILE ${_d}/fail${_jobs}/sweep.csv.errors.txt "^case 5: toy case: c out of range"
                       CSV ${_d}/fail${_jobs}/sweep.csv 24
                       CMD $<TARGET_FILE:sweep_driver> ${_toy} --jobs ${_jobs} --fail-case 5 --out ${_d}/fail${_jobs})
endforeach()
# Case 5 kills worker 1 of 2 (cases 1, 3, 5, ...): cases 1 and 3 are kept, 5, 7, ..., 23 (10
# cases) listed as without result: 1 header + 14 rows.
proppant_sweep_check("a worker process that dies is reported" nonzero "worker process 1 of 2 exited with status 9"
                     ERRFILE ${_d}/die/sweep.csv.errors.txt "^case 5: no result.*case 23: no result"
                     CSV ${_d}/die/sweep.csv 15
                     CMD $<TARGET_FILE:sweep_driver> ${_toy} --jobs 2 --die-case 5 --out ${_d}/die)
proppant_sweep_check("0 processes is refused" nonzero "run_sweep: processes = 0; valid: an integer >= 1"
                     CMD $<TARGET_FILE:sweep_driver> ${_toy} --jobs 0 --out ${_d}/bad)
proppant_sweep_check("more processes than cases is refused" nonzero "sweep: 30 workers \\(ranks or processes\\) for 24 cases"
                     CMD $<TARGET_FILE:sweep_driver> ${_toy} --jobs 30 --out ${_d}/bad)
proppant_sweep_check("an empty case list is refused" nonzero "cases = 0: the case list is empty"
                     CMD $<TARGET_FILE:sweep_driver> --cases 0 --jobs 2 --out ${_d}/bad)

if(TARGET proppant::mpi AND MPIEXEC_EXECUTABLE)
  add_executable(sweep_driver_mpi sweep_driver.cpp)
  target_include_directories(sweep_driver_mpi PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  target_link_libraries(sweep_driver_mpi PRIVATE proppant::proppant proppant::mpi proppant_warnings)
  # The MPI header on its own with -Werror (the generic header check sees it without MPI: empty).
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/mpi_sweep_header_check.cpp
       CONTENT "#include <proppant/io/mpi_sweep.hpp>\n#include <proppant/io/mpi_sweep.hpp>\n")
  add_library(proppant_mpi_header_check OBJECT ${CMAKE_CURRENT_BINARY_DIR}/mpi_sweep_header_check.cpp)
  target_link_libraries(proppant_mpi_header_check PRIVATE proppant::proppant proppant::mpi proppant_warnings)

  set(_mpiexec ${MPIEXEC_EXECUTABLE} ${MPIEXEC_PREFLAGS})
  execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE _mpiexec_version ERROR_QUIET)
  if(_mpiexec_version MATCHES "Open MPI|OpenRTE")
    list(APPEND _mpiexec --oversubscribe)  # 3 ranks on a 2-core machine
  endif()
  proppant_sweep_run("mpiexec -n 2" sweep_mpi2 mpi2 ${_mpiexec} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:sweep_driver_mpi>)
  proppant_sweep_run("mpiexec -n 3" sweep_mpi3 mpi3 ${_mpiexec} ${MPIEXEC_NUMPROC_FLAG} 3 $<TARGET_FILE:sweep_driver_mpi>)
  proppant_sweep_check("failing case is reported (mpiexec -n 2)" nonzero "case 5: toy case: c out of range"
                       ERRFILE ${_d}/failmpi/sweep.csv.errors.txt "^case 5: toy case: c out of range"
                       CSV ${_d}/failmpi/sweep.csv 24
                       CMD ${_mpiexec} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:sweep_driver_mpi> ${_toy}
                           --fail-case 5 --out ${_d}/failmpi)
  proppant_sweep_check("more ranks than cases is refused (mpiexec -n 3)" nonzero
                       "sweep: 3 workers \\(ranks or processes\\) for 2 cases"
                       CMD ${_mpiexec} ${MPIEXEC_NUMPROC_FLAG} 3 $<TARGET_FILE:sweep_driver_mpi> --cases 2
                           --out ${_d}/bad)
else()
  message(STATUS "proppant: MPI or mpiexec not found: the mpiexec sweep tests are not registered")
endif()
