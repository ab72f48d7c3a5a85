# ctest helper: the flow bookkeeping of a run (flow_split.csv of example 09) closes: every step,
# inlet + inflow through the mask's solid faces = outlet 1 + branch outlet, to round-off
# (balance_error <= 1e-9), and the time-averaged split is a fraction. Usage:
#   cmake -DCSV=DIR/flow_split.csv -P check_flow_split.cmake
file(STRINGS ${CSV} _lines)
list(LENGTH _lines _n)
if(NOT _n EQUAL 2)
  message(FATAL_ERROR "${CSV}: expected a header and one row, found ${_n} lines")
endif()
list(GET _lines 0 _head)
list(GET _lines 1 _row)
string(REPLACE "," ";" _head "${_head}")
string(REPLACE "," ";" _row "${_row}")
list(FIND _head balance_error _ib)
list(FIND _head split_mean _is)
if(_ib LESS 0 OR _is LESS 0)
  message(FATAL_ERROR "${CSV}: columns balance_error / split_mean missing")
endif()
list(GET _row ${_ib} _balance)
list(GET _row ${_is} _split)
# CMake has no floating-point comparison: compare the exponent of a number printed as %g.
if(NOT _balance MATCHES "^(0|[0-9.]+e-([1-9][0-9]|0?9))$")
  message(FATAL_ERROR "${CSV}: balance_error = ${_balance}, expected <= 1e-9 (inlet + wall inflow = outlets)")
endif()
if(NOT _split MATCHES "^0\\.[0-9]+")
  message(FATAL_ERROR "${CSV}: split_mean = ${_split}, expected a fraction in (0, 1)")
endif()
message(STATUS "flow_split.csv: balance_error ${_balance}, split_mean ${_split}")
