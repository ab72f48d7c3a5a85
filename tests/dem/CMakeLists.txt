# DEM tests that need their own process: a checkpoint written by one run and resumed by
# another must continue bitwise as the uninterrupted run.
add_executable(dem_checkpoint_driver checkpoint_driver.cpp)
target_link_libraries(dem_checkpoint_driver PRIVATE proppant::proppant proppant_warnings)
set(_ck ${PROPPANT_TEST_OUTPUT_DIR}/dem_checkpoint)
add_test(NAME "dem: checkpoint, uninterrupted run" COMMAND dem_checkpoint_driver full ${_ck})
set_tests_properties("dem: checkpoint, uninterrupted run" PROPERTIES FIXTURES_SETUP dem_checkpoint_full)
add_test(NAME "dem: checkpoint, run resumed in a new process" COMMAND dem_checkpoint_driver resume ${_ck})
set_tests_properties("dem: checkpoint, run resumed in a new process" PROPERTIES
                     FIXTURES_REQUIRED dem_checkpoint_full FIXTURES_SETUP dem_checkpoint_resumed)
add_test(NAME "dem: checkpoint, resumed state is bitwise the uninterrupted state"
         COMMAND ${CMAKE_COMMAND} -E compare_files ${_ck}/full_end.bin ${_ck}/resumed_end.bin)
set_tests_properties("dem: checkpoint, resumed state is bitwise the uninterrupted state" PROPERTIES
                     FIXTURES_REQUIRED "dem_checkpoint_full;dem_checkpoint_resumed")
