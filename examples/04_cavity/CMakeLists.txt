proppant_add_example(04_cavity SOURCES main.cpp TEST_ARGS --n 32 --re 100 --t-end 2)
# Bad command lines, as a new user types them: a malformed number, an unknown option, a missing value.
proppant_add_usage_test(04_cavity 2 "option --n: 'abc' is not valid; expected an integer" --n abc)
proppant_add_usage_test(04_cavity 2 "unknown option '--nope'" --nope 3)
proppant_add_usage_test(04_cavity 2 "option --re needs a value" --re)
# A grid this machine cannot hold: the engine refuses it, naming the grid and the bytes (status 1).
proppant_add_usage_test(04_cavity 1 "IncompressibleFlow: a 100000 x 100000 x 1 grid needs [0-9.e+]+ bytes" --n 100000)
