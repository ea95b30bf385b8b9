# Tests of the GRANULAR-LIQUID package, registered with ctest.
#   unit/   : LAMMPS-independent physics kernels (fast gtest executable)
#   lammps/ : command-level tests on LAMMPS's LAMMPSTest fixture, linked to liblammps
#   python/ : tests that drive LAMMPS through its Python module or run lmp under mpirun
#   hook/   : the two ways of building the package into LAMMPS
#   style/  : the sources follow LAMMPS' clang-format style
#   bench/  : a smoke run of the benchmark harness (no timing is asserted)
find_package(GTest REQUIRED)

file(GLOB GRANLIQ_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
add_executable(granliq_unit_tests ${GRANLIQ_UNIT_TEST_SOURCES})
target_link_libraries(granliq_unit_tests PRIVATE granliq_kernels GTest::gtest GTest::gtest_main)
target_compile_definitions(granliq_unit_tests PRIVATE
  GRANLIQ_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")
add_test(NAME unit COMMAND granliq_unit_tests)
set_tests_properties(unit PROPERTIES LABELS "unit")

if(GRANLIQ_WITH_LAMMPS)
  add_subdirectory(lammps)
  add_subdirectory(python)
  add_subdirectory(bench)

  add_test(NAME hook_configure
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hook/check_hook.sh ${GRANLIQ_LAMMPS_DIR}
                   ${PROJECT_SOURCE_DIR}/lammps-package/cmake/GranularLiquid.cmake)
  add_test(NAME superbuild_source_dir
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hook/check_source_dir.sh ${PROJECT_SOURCE_DIR}
                   ${GRANLIQ_LAMMPS_DIR})
  set_tests_properties(hook_configure superbuild_source_dir PROPERTIES LABELS "build")
  add_test(NAME code_style
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/style/check_format.sh ${GRANLIQ_LAMMPS_DIR}
                   ${PROJECT_SOURCE_DIR}/lammps-package/GRANULAR-LIQUID)
  set_tests_properties(code_style PROPERTIES LABELS "style")
endif()
