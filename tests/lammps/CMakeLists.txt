# Command-level tests of the package inside LAMMPS (LAMMPSTest fixture from LAMMPS's unittest/)
file(GLOB GRANLIQ_LAMMPS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(granliq_lammps_tests ${GRANLIQ_LAMMPS_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_include_directories(granliq_lammps_tests PRIVATE
  ${GRANLIQ_LAMMPS_DIR}/unittest/testing ${GRANLIQ_PKG_DIR} ${GRANLIQ_LAMMPS_DIR}/src/GRANULAR)
target_link_libraries(granliq_lammps_tests PRIVATE lammps granliq_kernels GTest::gmock)
add_test(NAME lammps COMMAND granliq_lammps_tests)
set_tests_properties(lammps PROPERTIES LABELS "lammps"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
