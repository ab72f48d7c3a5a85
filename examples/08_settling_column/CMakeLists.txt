proppant_add_example(08_settling_column SOURCES main.cpp
                     TEST_ARGS --quick --processes 2 --fresh)
proppant_add_usage_test(08_settling_column 2 "option --column: 'half' is not valid; expected one of open closed"
                        --column half)
proppant_add_usage_test(08_settling_column 2 "option --d-over-w" --d-over-w 1.0)
proppant_add_usage_test(08_settling_column 2 "option --figure: '4.1' is not valid" --figure 4.1)
proppant_add_usage_test(08_settling_column 2 "option --lubrication-min-gap" --lubrication-min-gap 0.6)
