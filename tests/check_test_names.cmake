# Fails when a Catch2 test name contains ';'. catch_discover_tests passes the listed names through a
# CMake list, so a ';' splits one test into two ctest entries that each match nothing (or the wrong
# test) and the real test silently never runs as itself.
# Usage: cmake -DROOT=<source dir> -P check_test_names.cmake
file(GLOB_RECURSE _sources ${ROOT}/tests/*.cpp)
set(_bad "")
foreach(_f IN LISTS _sources)
  file(READ ${_f} _text)
  # Bracket-argument-free scan: TEST_CASE( then optional whitespace then a string literal with ';'.
  string(REGEX MATCHALL "(TEST_CASE|SCENARIO|TEMPLATE_TEST_CASE)\\([ \t\r\n]*\"[^\"]*\"" _names "${_text}")
  foreach(_n IN LISTS _names)
    # A ';' in the match would itself have split the list above: detect by the missing closing quote.
    if(NOT _n MATCHES "\"$")
      file(RELATIVE_PATH _rel ${ROOT} ${_f})
      list(APPEND _bad "${_rel}")
    endif()
  endforeach()
endforeach()
if(_bad)
  list(REMOVE_DUPLICATES _bad)
  string(REPLACE ";" "\n  " _msg "${_bad}")
  message(FATAL_ERROR "test names contain ';' (ctest's discovery splits them) in:\n  ${_msg}")
endif()
list(LENGTH _sources _count)
message(STATUS "no test name contains ';' (${_count} files scanned)")
