cmake_minimum_required(VERSION 3.25)

# The version is defined once, in include/proppant/version.hpp.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/include/proppant/version.hpp" _pv)
string(REGEX MATCH "PROPPANT_VERSION_MAJOR ([0-9]+)" _ "${_pv}")
set(_major "${CMAKE_MATCH_1}")
string(REGEX MATCH "PROPPANT_VERSION_MINOR ([0-9]+)" _ "${_pv}")
set(_minor "${CMAKE_MATCH_1}")
string(REGEX MATCH "PROPPANT_VERSION_PATCH ([0-9]+)" _ "${_pv}")
set(_patch "${CMAKE_MATCH_1}")

project(proppant VERSION ${_major}.${_minor}.${_patch}
        DESCRIPTION "Header-only C++20 physics of proppant transport in hydraulic fractures"
        LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(PROPPANT_TOP_LEVEL ON)
else()
  set(PROPPANT_TOP_LEVEL OFF)
endif()

option(PROPPANT_BUILD_TESTS "Build the test suite" ${PROPPANT_TOP_LEVEL})
option(PROPPANT_BUILD_EXAMPLES "Build the examples" ${PROPPANT_TOP_LEVEL})
option(PROPPANT_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ${PROPPANT_TOP_LEVEL})
option(PROPPANT_SANITIZE "Build our own targets with AddressSanitizer + UBSan" OFF)
option(PROPPANT_INSTALL "Generate install rules" ON)

if(PROPPANT_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Physics tests and examples are meant to run optimised.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(FFTW3 REQUIRED)

include(GNUInstallDirs)

add_library(proppant INTERFACE)
add_library(proppant::proppant ALIAS proppant)
target_compile_features(proppant INTERFACE cxx_std_20)
target_include_directories(proppant INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(proppant INTERFACE Eigen3::Eigen FFTW3::fftw3)

# Threads inside one run (FlowParams::threads): OpenMP for the flow engine's loops and FFTW's
# OpenMP library, both from Debian (libgomp, libfftw3-dev). An opt-in target, never exported: our
# tests and benchmarks link it; a user adds -fopenmp, -lfftw3_omp and -DPROPPANT_FFTW_THREADS.
find_package(OpenMP COMPONENTS CXX QUIET)
find_library(PROPPANT_FFTW3_OMP_LIBRARY NAMES fftw3_omp)
if(OpenMP_CXX_FOUND AND PROPPANT_FFTW3_OMP_LIBRARY)
  add_library(proppant_openmp INTERFACE)
  target_link_libraries(proppant_openmp INTERFACE OpenMP::OpenMP_CXX ${PROPPANT_FFTW3_OMP_LIBRARY})
  target_compile_definitions(proppant_openmp INTERFACE PROPPANT_FFTW_THREADS)
endif()

# MPI for sweeps of independent cases (proppant/io/mpi_sweep.hpp), optional: an opt-in target,
# never exported, like proppant_openmp. A user links MPI and defines PROPPANT_HAVE_MPI.
option(PROPPANT_WITH_MPI "Build the MPI sweep driver and tests where MPI is found" ON)
if(PROPPANT_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(MPI_CXX_FOUND)
  add_library(proppant_mpi INTERFACE)
  add_library(proppant::mpi ALIAS proppant_mpi)
  target_link_libraries(proppant_mpi INTERFACE MPI::MPI_CXX)
  target_compile_definitions(proppant_mpi INTERFACE PROPPANT_HAVE_MPI)
  message(STATUS "proppant: MPI ${MPI_CXX_VERSION} found (proppant::mpi); mpiexec: ${MPIEXEC_EXECUTABLE}")
else()
  message(STATUS "proppant: MPI not found (or PROPPANT_WITH_MPI=OFF): sweeps run serially or in processes")
endif()

# Warnings (as errors) and sanitizers for our own targets only; never exported.
add_library(proppant_warnings INTERFACE)
target_compile_options(proppant_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Werror>)
if(PROPPANT_SANITIZE)
  # GCC 12 reports -Wmaybe-uninitialized false positives inside std::variant copies once ASan
  # instruments the code; the sanitizers check the real thing at run time.
  target_compile_options(proppant_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                     -fno-sanitize-recover=all
                                                     $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(proppant_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(PROPPANT_INSTALL)
  include(CMakePackageConfigHelpers)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS proppant EXPORT proppantTargets)
  set(PROPPANT_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/proppant)
  install(EXPORT proppantTargets NAMESPACE proppant:: DESTINATION ${PROPPANT_CMAKE_DIR})
  configure_package_config_file(cmake/proppantConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/proppantConfig.cmake INSTALL_DESTINATION ${PROPPANT_CMAKE_DIR})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/proppantConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/proppantConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/proppantConfigVersion.cmake
                cmake/FindFFTW3.cmake
          DESTINATION ${PROPPANT_CMAKE_DIR})
endif()

if(PROPPANT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PROPPANT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PROPPANT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
