proppant_add_example(10_planar_fracture SOURCES main.cpp TEST_ARGS --case radial-m --end-time 2 --quiet)
proppant_add_usage_test(10_planar_fracture 2 "option --case: 'nope' is not valid; expected one of" --case nope)
proppant_add_usage_test(10_planar_fracture 2 "option --n: '40' is not valid|must be odd" --case radial-m --n 40)
proppant_add_usage_test(10_planar_fracture 2 "option --settling: .nope. is not valid" --case table-5-1 --settling nope)
