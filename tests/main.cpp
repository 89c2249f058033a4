// One main for every test: MPI and Kokkos up before GoogleTest, and only rank 0 prints.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdio>

#include <Kokkos_Core.hpp>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int result = 0;
  {
    Kokkos::ScopeGuard kokkos(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (rank != 0) {
      auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
      delete listeners.Release(listeners.default_result_printer());
    }
    result = RUN_ALL_TESTS();
    // A filter that selects nothing is a registration error, not a pass.
    if (::testing::UnitTest::GetInstance()->test_to_run_count() == 0) {
      if (rank == 0) std::fprintf(stderr, "no test matches the filter: failing\n");
      result = 1;
    }
    // A test failing on any rank fails the run on every rank.
    MPI_Allreduce(MPI_IN_PLACE, &result, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  }
  MPI_Finalize();
  return result;
}
