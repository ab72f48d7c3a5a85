proppant_add_example(07_slot_transport SOURCES main.cpp
                     TEST_ARGS --d-over-w 0.5 --c 0.1 --seed 1 --cells-per-diameter 4 --re-s 100 --t-end 0.003)
proppant_add_usage_test(07_slot_transport 2 "option --case: 'triple' is not valid; expected one of multi single"
                        --case triple)
proppant_add_usage_test(07_slot_transport 2 "option --d-over-w" --d-over-w 1.5)
