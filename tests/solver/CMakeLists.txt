# The SIGKILL-resume test: a driver process killed with SIGKILL at a random step, resumed from
# its last checkpoint, its final state compared byte for byte with an uninterrupted run's.
add_executable(test_solver_checkpoint_driver checkpoint_driver.cpp)
target_link_libraries(test_solver_checkpoint_driver PRIVATE proppant::proppant proppant_warnings)
find_program(PROPPANT_BASH bash)
if(PROPPANT_BASH)
  add_test(NAME "solver:sigkill-resume"
           COMMAND ${PROPPANT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/sigkill_resume.sh
                   $<TARGET_FILE:test_solver_checkpoint_driver> ${PROPPANT_TEST_OUTPUT_DIR}/sigkill_resume 10)
endif()
