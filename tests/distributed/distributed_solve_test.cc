// The elastic test of a 2000-disk lattice solved on PETSc over 1 and 2 MPI
// ranks agrees with the serial matrix-free solve to 1e-6 of the largest
// bond action (tests/distributed/distributed_elastic_check.cc does the solve and
// the comparison; this test starts it under mpirun and reads its verdict).
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <string>

namespace swellcheck::distributed
{
  TEST(DistributedSolve, OneAndTwoRanksAgreeWithTheSerialElasticTest)
  {
    if (testing::run_shell("command -v mpirun").status != 0)
      GTEST_SKIP() << "mpirun not installed (Debian: openmpi-bin)";
    const std::string check = std::string(SWELLCHECK_BINARY_DIR) + "/tests/distributed/distributed_elastic_check 2000";
    for (const char *ranks : {"1", "2"})
      {
        const auto run = testing::run_shell("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -n " +
                                            std::string(ranks) + " --oversubscribe " + check);
        EXPECT_EQ(run.status, 0) << run.out;
        EXPECT_NE(run.out.find("ranks " + std::string(ranks) + " disks"), std::string::npos) << run.out;
      }
  }
} // namespace swellcheck::distributed
