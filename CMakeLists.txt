# Superbuild for the GRANULAR-LIQUID package: LAMMPS 4 Jul 2026 with the package compiled in,
# plus the package's tests and benchmarks.
#
#   cmake -S . -B build -G Ninja                       # LAMMPS from Debian's source package
#   cmake -S . -B build -DLAMMPS_SOURCE_DIR=/my/lammps  # a LAMMPS tree of your own (read only)
#   cmake -S . -B build -DLAMMPS_TARBALL=/path/lammps.tar.gz
#   cmake -S . -B build -DGRANLIQ_WITH_LAMMPS=OFF       # physics kernels and their tests only
cmake_minimum_required(VERSION 3.20)
project(granular_liquid LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRANLIQ_WITH_LAMMPS "Build LAMMPS with the GRANULAR-LIQUID package" ON)
option(GRANLIQ_ENABLE_TESTS "Build the package's tests and register them with ctest" ON)
option(GRANLIQ_ENABLE_BENCH "Build the Google Benchmark micro-benchmarks in bench/" ON)
set(LAMMPS_SOURCE_DIR "" CACHE PATH "An existing LAMMPS tree (the folder holding src/ and cmake/); never written to")
set(LAMMPS_TARBALL "" CACHE FILEPATH "A local LAMMPS source tarball to unpack instead of downloading")
set(GRANLIQ_CACHE_DIR "$ENV{HOME}/.cache/granular-liquid" CACHE PATH "Cache for the downloaded LAMMPS source")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set(GRANLIQ_PKG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/lammps-package/GRANULAR-LIQUID)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/lammps-package/cmake)

# LAMMPS-independent physics kernels (liquid_*.cpp), used by the unit tests and benchmarks
file(GLOB GRANLIQ_KERNEL_SOURCES CONFIGURE_DEPENDS ${GRANLIQ_PKG_DIR}/liquid_*.cpp)
add_library(granliq_kernels STATIC ${GRANLIQ_KERNEL_SOURCES})
target_include_directories(granliq_kernels PUBLIC ${GRANLIQ_PKG_DIR})
set_target_properties(granliq_kernels PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(GRANLIQ_ENABLE_TESTS)
  enable_testing()
endif()

if(GRANLIQ_WITH_LAMMPS)
  include(LAMMPSSource)
  granliq_find_lammps_source(GRANLIQ_LAMMPS_DIR)
  message(STATUS "GRANULAR-LIQUID: LAMMPS source in ${GRANLIQ_LAMMPS_DIR}")

  # the project's LAMMPS: a normal HPC build (MPI, shared library for Python, FFTW, images)
  set(BUILD_MPI ON CACHE BOOL "" FORCE)
  set(BUILD_SHARED_LIBS ON CACHE BOOL "" FORCE)
  set(BUILD_OMP OFF CACHE BOOL "")
  set(LAMMPS_EXCEPTIONS ON CACHE BOOL "")
  foreach(pkg GRANULAR BPM KSPACE GRAPHICS)
    set(PKG_${pkg} ON CACHE BOOL "" FORCE)
  endforeach()
  set(FFT FFTW3 CACHE STRING "")
  set(WITH_PNG ON CACHE BOOL "")
  set(WITH_JPEG ON CACHE BOOL "")
  set(ENABLE_TESTING OFF CACHE BOOL "" FORCE)
  set(DOWNLOAD_POTENTIALS OFF CACHE BOOL "" FORCE)

  # styles must be registered before LAMMPS writes its style headers at configure time
  include(${GRANLIQ_LAMMPS_DIR}/cmake/Modules/StyleHeaderUtils.cmake)
  RegisterStyles(${GRANLIQ_PKG_DIR})
  RegisterPackages(${GRANLIQ_PKG_DIR})
  add_subdirectory(${GRANLIQ_LAMMPS_DIR}/cmake lammps)

  include(GranularLiquidSources)
  granliq_add_package_sources(lammps ${GRANLIQ_PKG_DIR})
endif()

if(GRANLIQ_ENABLE_TESTS)
  add_subdirectory(tests)
endif()
if(GRANLIQ_ENABLE_BENCH)
  add_subdirectory(bench)
endif()
