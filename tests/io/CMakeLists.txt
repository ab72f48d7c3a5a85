# io tests that need their own processes: the sweep runner (tests/io/sweep.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/sweep.cmake)
