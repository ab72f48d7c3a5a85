proppant_add_example(02_dem_impact_benchmarks SOURCES main.cpp TEST_ARGS --steps-per-contact 400)
proppant_add_usage_test(02_dem_impact_benchmarks 2 "option --steps-per-contact: 'x' is not valid" --steps-per-contact x)

# The live LIGGGHTS 3.8 peer (bench/peers/liggghts/impact_peer.py), registered only when
# LIGGGHTS is found at configure time; the recorded-CSV tests in test_dem run either way.
# Each live test takes ~30-40 s (LIGGGHTS runs every sweep of tests 4, 5, 6 and the two-sphere
# tests 6 and 8, or every point of the paper's curves); they are the peer comparison itself.
find_program(PROPPANT_LIGGGHTS_EXECUTABLE NAMES liggghts)
find_program(PROPPANT_PYTHON3_EXECUTABLE NAMES python3 HINTS /usr/bin)  # Debian's, as the figures use
if(PROPPANT_BUILD_TESTS AND PROPPANT_LIGGGHTS_EXECUTABLE AND PROPPANT_PYTHON3_EXECUTABLE)
  set(_peer ${PROJECT_SOURCE_DIR}/bench/peers/liggghts/impact_peer.py)
  add_test(NAME "dem: LIGGGHTS 3.8 impacts live, tests 4 5 6 and two-sphere 6 8 (3 % limit)"
           COMMAND ${PROPPANT_PYTHON3_EXECUTABLE} ${_peer} --example $<TARGET_FILE:example_02_dem_impact_benchmarks>
                   --liggghts ${PROPPANT_LIGGGHTS_EXECUTABLE} --work ${CMAKE_BINARY_DIR}/peer_liggghts_impacts_ctest)
  add_test(NAME "dem: LIGGGHTS 3.8 live at the paper's points equals the recorded reference"
           COMMAND ${PROPPANT_PYTHON3_EXECUTABLE} ${_peer} --paper --example $<TARGET_FILE:example_02_dem_impact_benchmarks>
                   --liggghts ${PROPPANT_LIGGGHTS_EXECUTABLE} --work ${CMAKE_BINARY_DIR}/peer_liggghts_paper_ctest
                   --check-paper-reference ${PROJECT_SOURCE_DIR}/tests/dem/reference/liggghts_chung_ooi_paper_points.csv)
  set_tests_properties("dem: LIGGGHTS 3.8 impacts live, tests 4 5 6 and two-sphere 6 8 (3 % limit)"
                       "dem: LIGGGHTS 3.8 live at the paper's points equals the recorded reference"
                       PROPERTIES LABELS peer TIMEOUT 600)
else()
  message(STATUS "LIGGGHTS 3.8 (liggghts) or python3 not found: the live DEM peer tests "
                 "(bench/peers/liggghts/impact_peer.py) are not registered; the recorded-CSV tests stay")
endif()
