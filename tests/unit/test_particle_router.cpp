// ParticleRouter and voidage across ranks (ctest runs them on 1 and 2 ranks with the build's MPI
// launcher; main, with its --expected-ranks check, is tests/integration/mpi_gtest_main.cpp).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <numeric>

#include "ParticleRouter.h"
#include "StructuredGrid.h"
#include "Voidage.h"

namespace {
int rank() { int r; MPI_Comm_rank(MPI_COMM_WORLD, &r); return r; }
int size() { int s; MPI_Comm_size(MPI_COMM_WORLD, &s); return s; }
}  // namespace

TEST(ParticleRouter, records_reach_their_owner_and_answers_come_back_in_order)
{
    const int me = rank(), n = 1000 + 37 * me;
    std::vector<double> records;
    std::vector<int> destinations;
    for (int p = 0; p < n; ++p) {
        records.insert(records.end(), {double(me), double(p), 0.5 * p + me});
        destinations.push_back((p * 7 + me) % size());
    }
    rfb::ParticleRouter router(MPI_COMM_WORLD);
    const std::vector<double> got = router.send(records, 3, destinations);
    ASSERT_EQ(got.size(), size_t(router.receivedCount()) * 3);
    std::vector<double> answers;
    for (int i = 0; i < router.receivedCount(); ++i) {
        const int from = int(got[3 * i]), p = int(got[3 * i + 1]);
        ASSERT_EQ((p * 7 + from) % size(), me) << "record delivered to the wrong rank";
        answers.push_back(2.0 * got[3 * i + 2]);
    }
    const std::vector<double> back = router.reply(answers, 1);
    ASSERT_EQ(back.size(), size_t(n));
    for (int p = 0; p < n; ++p) ASSERT_EQ(back[p], 2.0 * (0.5 * p + me));
    int total = 0, received = router.receivedCount();
    MPI_Allreduce(&received, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    int sent = n, totalSent = 0;
    MPI_Allreduce(&sent, &totalSent, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    EXPECT_EQ(total, totalSent);
}

TEST(ParticleRouter, voidage_is_conserved_to_round_off_for_any_rank_count)
{
    // Each rank holds a share of the bed (the DEM decomposition); cells are owned round-robin
    // (a CFD decomposition unrelated to it). Parts of particles travel to their cell's owner.
    const rfb::CylindricalGrid grid({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, rfb::GradedAxis::graded(0.02, 0.06, 12, 0.5), 30,
                                    rfb::GradedAxis::uniform(-0.0255, 0.0255, 10));
    const int me = rank(), ranks = size();
    unsigned seed = 11;
    auto uniform = [&seed]() { seed = seed * 1664525u + 1013904223u; return (seed >> 8) / 16777216.0; };
    std::vector<rfb::Vector3> centres;
    for (int p = 0; p < 30000; ++p) {
        const double r = 0.047 + 0.0125 * uniform(), t = 2 * M_PI * uniform(), y = -0.0245 + 0.049 * uniform();
        if (p % ranks == me) centres.push_back({r * std::cos(t), y, r * std::sin(t)});
    }
    const double radius = 0.001, partVolume = 4.0 / 3.0 * M_PI * radius * radius * radius / 24.0;
    std::vector<double> records;
    std::vector<int> owners;
    double outside = 0.0;
    std::vector<rfb::VolumePart> pieces;
    for (const auto& c : centres) {
        // the solver's kernel (coupling/Voidage.h): the 24 parts of the divided method
        rfb::particleVolumeParts(grid, rfb::VoidageMethod::Divided, c, radius, pieces);
        for (const auto& piece : pieces) {
            EXPECT_DOUBLE_EQ(piece.volume, partVolume);
            if (piece.cell < 0) { outside += piece.volume; continue; }
            records.insert(records.end(), {double(piece.cell), piece.volume});
            owners.push_back(piece.cell % ranks);
        }
    }
    rfb::ParticleRouter router(MPI_COMM_WORLD);
    const std::vector<double> got = router.send(records, 2, owners);
    std::vector<double> solid(grid.cellCount(), 0.0);
    for (int i = 0; i < router.receivedCount(); ++i) {
        const int cell = int(got[2 * i]);
        ASSERT_EQ(cell % ranks, me);
        solid[cell] += got[2 * i + 1];
    }
    double mine = std::accumulate(solid.begin(), solid.end(), 0.0) + outside, total = 0.0;
    MPI_Allreduce(&mine, &total, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    const double expected = 30000 * 4.0 / 3.0 * M_PI * radius * radius * radius;
    EXPECT_NEAR(total, expected, 1e-13 * expected);
}
