# Smoke test of the benchmark harness bench/run_benchmarks.py (label "bench"): runs it in its
# --quick mode with tiny sizes and one repetition and checks the JSON it writes (keys present,
# timings positive). No timing is asserted: the benchmarks themselves are not tests.
# Registered from tests/CMakeLists.txt (add_subdirectory(bench) in the GRANLIQ_WITH_LAMMPS block).
find_program(GRANLIQ_BENCH_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GRANLIQ_BENCH_PYTHON)
  find_program(GRANLIQ_BENCH_PYTHON python3 REQUIRED)
endif()
find_program(GRANLIQ_BENCH_MPIEXEC NAMES mpirun mpiexec)
add_test(NAME bench_smoke
         COMMAND ${GRANLIQ_BENCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_smoke.py
                 --lmp ${CMAKE_BINARY_DIR}/lmp --mpirun ${GRANLIQ_BENCH_MPIEXEC}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(bench_smoke PROPERTIES LABELS "bench" TIMEOUT 180
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
