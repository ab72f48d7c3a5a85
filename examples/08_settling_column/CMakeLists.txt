proppant_add_example(08_settling_column SOURCES main.cpp
                     TEST_ARGS --d-over-w 0.5 --c 0.1 --cells-per-diameter 4 --height-diameters 12 --t-end 0.004)
proppant_add_usage_test(08_settling_column 2 "option --column: 'half' is not valid; expected one of open closed"
                        --column half)
proppant_add_usage_test(08_settling_column 2 "option --d-over-w" --d-over-w 1.0)
