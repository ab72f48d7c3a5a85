proppant_add_example(06_settling_sphere SOURCES main.cpp
                     TEST_ARGS --case E4 --cells-per-diameter 4 --t-end 0.05 --no-plot)
proppant_add_usage_test(06_settling_sphere 2 "option --case: 'E5' is not valid; expected one of E1 E2 E3 E4" --case E5)
proppant_add_usage_test(06_settling_sphere 2 "option --scheme" --scheme lbm)
if(TARGET proppant_openmp)
  target_link_libraries(example_06_settling_sphere PRIVATE proppant_openmp)  # --threads
endif()
