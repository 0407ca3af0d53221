// VoidageSmoother (coupling/VoidageSmoother.h): conservative to round-off on the cases' grids,
// walls and periodic faces included; bounded; a Gaussian of the set length on a fine grid; and
// the grids' faces against their own geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "StructuredGrid.h"
#include "Voidage.h"
#include "VoidageSmoother.h"

namespace {

double total(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

}  // namespace

TEST(VoidageSmoother, conserves_the_solid_volume_on_the_annulus_with_covers_and_periodic)
{
    for (const bool periodicAxial : {false, true}) {
        const rfb::CylindricalGrid grid({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, rfb::GradedAxis::graded(0.02, 0.06, 12, 0.5), 30,
                                        rfb::GradedAxis::uniform(-0.0255, 0.0255, 10));
        const bool periodic[3] = {false, false, periodicAxial};
        const rfb::VoidageSmoother smoother(grid, 0.004, periodic);
        // a packed layer against the outer wall and a lump at one cover: the walls hold the volume
        std::vector<double> solid(grid.cellCount(), 0.0);
        for (int c = 0; c < grid.cellCount(); ++c) {
            const rfb::Vector3 x = grid.cellCentre(c);
            if (std::hypot(x.x, x.z) > 0.048) solid[c] = 0.6 * grid.cellVolume(c);
            if (x.y > 0.02 && x.x > 0.03) solid[c] = 0.55 * grid.cellVolume(c);
        }
        const double before = total(solid);
        smoother.smooth(solid);
        EXPECT_NEAR(total(solid), before, 1e-14 * before) << "periodic axial " << periodicAxial;
        for (int c = 0; c < grid.cellCount(); ++c) {
            EXPECT_GE(solid[c], -1e-18);
            EXPECT_LE(solid[c] / grid.cellVolume(c), 0.6 + 1e-12);  // bounded by the largest fraction
        }
        EXPECT_GT(smoother.steps(), 0);
    }
}

TEST(VoidageSmoother, spreads_a_point_into_a_gaussian_of_the_set_length)
{
    // one cell's volume in the middle of a fine 1-D column: the second moment after smoothing is
    // L^2 (diffusion for tau = L^2 / 2 with unit diffusivity)
    const int n = 401;
    const double h = 1e-4, L = 2e-3;
    const rfb::CartesianGrid grid(rfb::GradedAxis::uniform(0, h, 1), rfb::GradedAxis::uniform(0, h, 1),
                                  rfb::GradedAxis::uniform(-0.5 * n * h, 0.5 * n * h, n));
    const bool periodic[3] = {false, false, false};
    const rfb::VoidageSmoother smoother(grid, L, periodic);
    std::vector<double> solid(n, 0.0);
    solid[n / 2] = 1.0;
    smoother.smooth(solid);
    double mass = 0, second = 0;
    for (int c = 0; c < n; ++c) {
        mass += solid[c];
        second += solid[c] * std::pow(grid.cellCentre(c).z, 2);
    }
    EXPECT_NEAR(mass, 1.0, 1e-14);
    // the cell's own width adds h^2/12; the explicit steps' error is O(dtau)
    EXPECT_NEAR(std::sqrt(second / mass), std::sqrt(L * L + h * h / 12), 0.01 * L);
}

TEST(VoidageSmoother, passes_volume_across_periodic_faces_only_when_periodic)
{
    const rfb::CartesianGrid grid(rfb::GradedAxis::uniform(0, 0.01, 10), rfb::GradedAxis::uniform(0, 0.001, 1),
                                  rfb::GradedAxis::uniform(0, 0.001, 1));
    for (const bool px : {false, true}) {
        const bool periodic[3] = {px, false, false};
        const rfb::VoidageSmoother smoother(grid, 0.002, periodic);
        std::vector<double> solid(10, 0.0);
        solid[0] = 1e-9;
        smoother.smooth(solid);
        EXPECT_NEAR(total(solid), 1e-9, 1e-23);
        if (px) EXPECT_GT(solid[9], 1e-12) << "periodic: the last cell gets volume across the closure";
        else EXPECT_LT(solid[9], solid[1] * 1e-3) << "a wall: the last cell is far";
    }
}

TEST(VoidageSmoother, grid_faces_match_the_geometry)
{
    // Cartesian 2 x 3 x 1: interior faces only unless periodic; area / distance by hand
    const rfb::CartesianGrid box(rfb::GradedAxis::uniform(0, 2, 2), rfb::GradedAxis::uniform(0, 3, 3),
                                 rfb::GradedAxis::uniform(0, 1, 1));
    const bool none[3] = {false, false, false}, all[3] = {true, true, true};
    EXPECT_EQ(box.faces(none).size(), 1u * 3 + 2u * 2);
    // periodic: x closes (2 cells: a second face), y closes, z has one cell (no self face)
    EXPECT_EQ(box.faces(all).size(), 2u * 3 + 2u * 3);
    for (const rfb::GridFace& f : box.faces(none)) EXPECT_DOUBLE_EQ(f.areaOverDistance, 1.0);
    // annulus: radial face at r: r dtheta dz / dr
    const rfb::CylindricalGrid ring({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, rfb::GradedAxis::uniform(1, 3, 2), 4,
                                    rfb::GradedAxis::uniform(0, 1, 1));
    const auto faces = ring.faces(none);
    EXPECT_EQ(faces.size(), 4u + 2u * 4);  // 4 radial, 2 rings x 4 sector faces
    EXPECT_DOUBLE_EQ(faces[0].areaOverDistance, 2.0 * (M_PI / 2) * 1.0 / 1.0);
    EXPECT_DOUBLE_EQ(faces[1].areaOverDistance, 1.0 * 1.0 / (1.5 * M_PI / 2));
}

TEST(VoidageSmoother, rejects_a_length_that_is_not_positive)
{
    const rfb::CartesianGrid box(rfb::GradedAxis::uniform(0, 1, 2), rfb::GradedAxis::uniform(0, 1, 1),
                                 rfb::GradedAxis::uniform(0, 1, 1));
    const bool none[3] = {false, false, false};
    EXPECT_THROW(rfb::VoidageSmoother(box, 0.0, none), std::invalid_argument);
    EXPECT_THROW(rfb::VoidageSmoother(box, -1.0, none), std::invalid_argument);
}

TEST(Voidage, one_kernel_for_centre_and_divided)
{
    const rfb::CartesianGrid box(rfb::GradedAxis::uniform(0, 0.01, 10), rfb::GradedAxis::uniform(0, 0.01, 10),
                                 rfb::GradedAxis::uniform(0, 0.01, 10));
    std::vector<rfb::VolumePart> parts;
    const double r = 0.0012, volume = 4.0 / 3.0 * M_PI * r * r * r;
    rfb::particleVolumeParts(box, rfb::VoidageMethod::Centre, {0.0051, 0.0051, 0.0051}, r, parts);
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_EQ(parts[0].cell, box.locate({0.0051, 0.0051, 0.0051}));
    EXPECT_DOUBLE_EQ(parts[0].volume, volume);
    rfb::particleVolumeParts(box, rfb::VoidageMethod::Divided, {0.0051, 0.0051, 0.0051}, r, parts);
    ASSERT_EQ(parts.size(), 24u);
    double sum = 0;
    for (const auto& p : parts) sum += p.volume;
    EXPECT_NEAR(sum, volume, 1e-15 * volume);
    // a particle astride cell faces spreads over several cells
    std::vector<int> cells;
    for (const auto& p : parts) cells.push_back(p.cell);
    std::sort(cells.begin(), cells.end());
    EXPECT_GT(std::unique(cells.begin(), cells.end()) - cells.begin(), 1);
}
