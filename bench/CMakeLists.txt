# Google Benchmark micro-benchmarks of the physics kernels (bench/micro/bench_*.cpp).
# The LAMMPS-level benchmarks (wet vs dry, lattice vs film, ranks) are scripts in bench/.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "GRANULAR-LIQUID: Google Benchmark not found, micro-benchmarks skipped")
  return()
endif()
file(GLOB GRANLIQ_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro/bench_*.cpp)
if(GRANLIQ_BENCH_SOURCES)
  add_executable(granliq_micro_bench ${GRANLIQ_BENCH_SOURCES})
  target_link_libraries(granliq_micro_bench PRIVATE granliq_kernels benchmark::benchmark benchmark::benchmark_main)
endif()
