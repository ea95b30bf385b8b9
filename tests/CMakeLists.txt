# Tests of the GRANULAR-LIQUID package, registered with ctest.
#   unit/   : LAMMPS-independent physics kernels (fast gtest executable)
#   lammps/ : command-level tests on LAMMPS's LAMMPSTest fixture, linked to liblammps
#   python/ : tests that drive LAMMPS through its Python module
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
endif()

if(GRANLIQ_WITH_LAMMPS)
  add_test(NAME hook_configure
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hook/check_hook.sh ${GRANLIQ_LAMMPS_DIR}
                   ${PROJECT_SOURCE_DIR}/lammps-package/cmake/GranularLiquid.cmake)
  set_tests_properties(hook_configure PROPERTIES LABELS "build")
endif()
