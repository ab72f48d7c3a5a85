# Compile-fail tests (as Eigen's failtest): each <case>.cpp is an EXCLUDE_FROM_ALL target that
# ctest builds; the test passes when the build output contains the one-sentence static_assert
# of that mistake (docs/troubleshooting.md has a section per sentence). control.cpp is the
# positive control: the same machinery must build a correct combination.
set(_cases
  "wrong_slot_order|ResolvedSolver: argument 1 must be a Rheology"
  "not_a_contact_law|ResolvedSolver: argument 2 must be a ContactLaw"
  "not_a_coupling|ResolvedSolver: argument 3 must be a CouplingScheme"
  "not_a_geometry|ResolvedSolver: argument 4 must be a Geometry"
  "not_a_turbulence_model|ResolvedSolver: argument 5 must be a TurbulenceModel"
  "constant_viscosity_coupling|ResolvedSolver: this coupling's force integral assumes a constant viscosity"
  "bad_observer|ResolvedSolver::run: an observer must be callable as obs")
foreach(_entry IN LISTS _cases)
  string(REPLACE "|" ";" _pair "${_entry}")
  list(GET _pair 0 _case)
  list(GET _pair 1 _sentence)
  add_executable(compile_fail_${_case} EXCLUDE_FROM_ALL ${_case}.cpp)
  target_link_libraries(compile_fail_${_case} PRIVATE proppant::proppant)
  add_test(NAME compile_fail:${_case}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target compile_fail_${_case})
  set_tests_properties(compile_fail:${_case} PROPERTIES PASS_REGULAR_EXPRESSION "${_sentence}"
                       RESOURCE_LOCK compile_fail_build)
endforeach()
add_executable(compile_fail_control EXCLUDE_FROM_ALL control.cpp)
target_link_libraries(compile_fail_control PRIVATE proppant::proppant proppant_warnings)
add_test(NAME compile_fail:control COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target compile_fail_control)
set_tests_properties(compile_fail:control PROPERTIES RESOURCE_LOCK compile_fail_build)
