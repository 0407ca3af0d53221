// GoogleTest main for the tests that need MPI (LIGGGHTS hosted in the test process, the
// rank-crossing kernels of tests/unit/test_particle_router.cpp): MPI is up around all tests,
// only rank 0 writes a --gtest_output report, and the exit status is the worst over the ranks.
// --expected-ranks=N (or RFB_EXPECTED_RANKS=N): the run fails unless MPI_COMM_WORLD has N
// ranks, so that a launcher that started another number of ranks (or N serial copies) cannot
// pass for an N-rank run; rank 0 prints "MPI_Comm_size = N" (python/rfbcoating/mpi.py reads it).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

// The expected rank count: 0 when none is asked for, -1 when the value is not a positive integer.
int expectedRanks(int argc, char** argv)
{
    const char* text = std::getenv("RFB_EXPECTED_RANKS");
    const std::string flag = "--expected-ranks=";
    for (int i = 1; i < argc; ++i)
        if (std::strncmp(argv[i], flag.c_str(), flag.size()) == 0) text = argv[i] + flag.size();
    if (text == nullptr) return 0;
    char* end = nullptr;
    const long n = std::strtol(text, &end, 10);
    return (end != text && *end == '\0' && n > 0 && n < 1000000) ? int(n) : -1;
}

}  // namespace

int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    ::testing::InitGoogleTest(&argc, argv);
    int rank = 0, size = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    if (rank != 0) ::testing::GTEST_FLAG(output) = "";
    const int expected = expectedRanks(argc, argv);
    if (expected != 0) {
        if (rank == 0) std::printf("MPI_Comm_size = %d\n", size);
        if (expected != size) {
            if (rank == 0) {
                if (expected < 0)
                    std::fprintf(stderr, "error: --expected-ranks / RFB_EXPECTED_RANKS must be a positive integer\n");
                else
                    std::fprintf(stderr, "error: asked for %d MPI ranks, MPI_COMM_WORLD has %d\n", expected, size);
            }
            MPI_Finalize();
            return 1;
        }
    }
    int worst = RUN_ALL_TESTS(), all = 0;
    MPI_Allreduce(&worst, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    MPI_Finalize();
    return all;
}
