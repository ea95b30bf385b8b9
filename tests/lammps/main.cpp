// Entry point of the LAMMPS-level tests: MPI around googletest, as LAMMPS's own tests do.
#include "lammps.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdlib>
#include <cstring>

// read by LAMMPS's core.h: show LAMMPS output instead of capturing it
bool verbose = false;

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleMock(&argc, argv);
  const char *env = std::getenv("TEST_ARGS");
  if (env && std::strstr(env, "-v")) verbose = true;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "-v") == 0) verbose = true;
  const int rv = RUN_ALL_TESTS();
  MPI_Finalize();
  return rv;
}
