# Test suite: one Catch2 executable per layer (tests/<layer>/**/*.test.cpp), each test case
# registered with ctest; the header self-containment check; concept checks; package consumers.
find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(proppant_catch_main OBJECT catch_main.cpp)
target_link_libraries(proppant_catch_main PUBLIC Catch2::Catch2)

# Where tests may write files (examples' CSV, VTK), kept out of the source tree.
set(PROPPANT_TEST_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/output)
file(MAKE_DIRECTORY ${PROPPANT_TEST_OUTPUT_DIR})

file(GLOB _layer_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_dir IN LISTS _layer_dirs)
  if(NOT IS_DIRECTORY ${_dir})
    continue()
  endif()
  get_filename_component(_layer ${_dir} NAME)
  file(GLOB_RECURSE _sources CONFIGURE_DEPENDS ${_dir}/*.test.cpp)
  if(NOT _sources)
    continue()
  endif()
  add_executable(test_${_layer} ${_sources})
  target_link_libraries(test_${_layer} PRIVATE proppant::proppant proppant_warnings proppant_catch_main)
  target_compile_definitions(test_${_layer} PRIVATE
    PROPPANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PROPPANT_TEST_OUTPUT_DIR="${PROPPANT_TEST_OUTPUT_DIR}"
    PROPPANT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  if(_layer STREQUAL "cfd" AND TARGET proppant_openmp)
    target_link_libraries(test_${_layer} PRIVATE proppant_openmp)  # the threaded-run test
  endif()
  catch_discover_tests(test_${_layer} TEST_PREFIX "${_layer}: "
                       WORKING_DIRECTORY ${PROPPANT_TEST_OUTPUT_DIR})
  # A layer's extra test targets (drivers run by ctest in new processes, ...).
  if(EXISTS ${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()

# Every public header compiles on its own: one generated translation unit per header.
file(GLOB_RECURSE _headers RELATIVE ${PROJECT_SOURCE_DIR}/include CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/include/proppant/*.hpp)
set(_tus)
foreach(_h IN LISTS _headers)
  string(MAKE_C_IDENTIFIER "${_h}" _id)
  set(_tu ${CMAKE_CURRENT_BINARY_DIR}/header_check/${_id}.cpp)
  file(CONFIGURE OUTPUT ${_tu} CONTENT "#include <${_h}>\n#include <${_h}>  // include guard works\n")
  list(APPEND _tus ${_tu})
endforeach()
add_library(proppant_header_check OBJECT ${_tus})
target_link_libraries(proppant_header_check PRIVATE proppant::proppant proppant_warnings)

# Concepts checked both ways at compile time.
file(GLOB _static CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/static/*.cpp)
if(_static)
  add_library(proppant_static_checks OBJECT ${_static})
  target_link_libraries(proppant_static_checks PRIVATE proppant::proppant proppant_warnings)
endif()

# Compile-fail tests of the solver's role checks (tests/compile_fail/CMakeLists.txt).
add_subdirectory(compile_fail)

# The package as a user meets it: install, then build consumers against it.
set(_prefix ${CMAKE_BINARY_DIR}/package-prefix)
add_test(NAME package:install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${_prefix})
set_tests_properties(package:install PROPERTIES FIXTURES_SETUP proppant_installed)
add_test(NAME package:find_package
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/package/find_package
                 -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/package/find_package -DPREFIX=${_prefix}
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package/build_and_run.cmake)
set_tests_properties(package:find_package PROPERTIES FIXTURES_REQUIRED proppant_installed)
add_test(NAME package:add_subdirectory
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/package/add_subdirectory
                 -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/package/add_subdirectory
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package/build_and_run.cmake)

# Test names: a ';' splits a test in ctest's discovery (tests/check_test_names.cmake).
add_test(NAME lint:test-names
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.cmake)

# Formatting: every C++ file matches the root .clang-format (where clang-format is installed).
find_program(PROPPANT_CLANG_FORMAT NAMES clang-format clang-format-14)
if(PROPPANT_CLANG_FORMAT)
  add_test(NAME format:clang-format
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${PROPPANT_CLANG_FORMAT} -DROOT=${PROJECT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
endif()
