// Cell location and voidage: conservation to round-off, face conventions, outside counting.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "StructuredGrid.h"
#include "Voidage.h"

using rfb::Vector3;

namespace {
// The paper's RFB grid: annulus from the filter (0.02 m) to R = 0.06 m, 12 graded radial cells,
// 30 in theta, 10 along the 0.051 m depth.
rfb::CylindricalGrid paperAnnulus()
{
    return rfb::CylindricalGrid({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, rfb::GradedAxis::graded(0.02, 0.06, 12, 0.5),
                                30, rfb::GradedAxis::uniform(-0.0255, 0.0255, 10));
}

std::vector<Vector3> bedParticles(int n, std::vector<double>& radii)
{
    std::vector<Vector3> centres;
    unsigned seed = 7;
    auto uniform = [&seed]() { seed = seed * 1664525u + 1013904223u; return (seed >> 8) / 16777216.0; };
    for (int p = 0; p < n; ++p) {
        const double r = 0.047 + 0.012 * uniform(), t = 2 * M_PI * uniform(), y = -0.0245 + 0.049 * uniform();
        centres.push_back({r * std::cos(t), y, r * std::sin(t)});
        radii.push_back(0.001);
    }
    return centres;
}
}  // namespace

TEST(GradedAxis, faces_follow_conventions)
{
    const rfb::GradedAxis axis = rfb::GradedAxis::uniform(0.0, 1.0, 10);
    EXPECT_EQ(axis.locate(0.0), 0);
    EXPECT_EQ(axis.locate(0.3), 3);  // on an interior face: the cell above
    EXPECT_EQ(axis.locate(1.0), 9);  // on the last face: the last cell
    EXPECT_EQ(axis.locate(1.0000001), -1);
    EXPECT_EQ(axis.locate(-1e-12), -1);
    EXPECT_EQ(axis.locate(std::nan("")), -1);
}

TEST(GradedAxis, a_periodic_axis_wraps_what_lies_beyond_its_ends)
{
    rfb::GradedAxis axis = rfb::GradedAxis::uniform(-0.003, 0.003, 2);
    axis.setPeriodic(true);
    EXPECT_EQ(axis.locate(-0.0031), 1);  // 0.1 mm beyond the first face: the last cell
    EXPECT_EQ(axis.locate(0.0031), 0);   // beyond the last face: the first cell
    EXPECT_EQ(axis.locate(0.003), 1);    // the last face itself stays in the last cell
    EXPECT_EQ(axis.locate(0.0149), 1);   // two lengths away and more
    EXPECT_EQ(axis.locate(std::nan("")), -1);
    EXPECT_EQ(axis.locate(INFINITY), -1);
}

TEST(GradedAxis, grading_ratio_and_faces_match_blockmesh_convention)
{
    const rfb::GradedAxis axis = rfb::GradedAxis::graded(0.02, 0.06, 12, 0.5);
    const double first = axis.face(1) - axis.face(0), last = axis.face(12) - axis.face(11);
    EXPECT_NEAR(last / first, 0.5, 1e-12);
    EXPECT_DOUBLE_EQ(axis.face(12), 0.06);
    for (int i = 0; i < 12; ++i) EXPECT_EQ(axis.locate(0.5 * (axis.face(i) + axis.face(i + 1))), i);
}

TEST(CylindricalGrid, locates_cell_centres_in_their_own_cells)
{
    const rfb::CylindricalGrid grid = paperAnnulus();
    ASSERT_EQ(grid.cellCount(), 12 * 30 * 10);
    double volume = 0.0;
    for (int c = 0; c < grid.cellCount(); ++c) {
        ASSERT_EQ(grid.locate(grid.cellCentre(c)), c);
        volume += grid.cellVolume(c);
    }
    EXPECT_NEAR(volume, M_PI * (0.06 * 0.06 - 0.02 * 0.02) * 0.051, 1e-15);
    EXPECT_EQ(grid.locate({0.01, 0, 0}), -1);   // inside the filter
    EXPECT_EQ(grid.locate({0.061, 0, 0}), -1);  // beyond the distributor
    EXPECT_GE(grid.locate({0.06, 0, 0}), 0);    // on the distributor: last radial cell
}

TEST(Voidage, solid_volume_is_conserved_to_round_off_for_both_methods)
{
    const rfb::CylindricalGrid grid = paperAnnulus();
    std::vector<double> radii;
    auto centres = bedParticles(30000, radii);
    // One particle straddles the distributor, one is lost beyond it: both must be accounted.
    centres.push_back({0.0, 0.0, 0.0598});
    centres.push_back({0.0, 0.0, 0.07});
    radii.push_back(0.001);
    radii.push_back(0.001);
    const double total = 30002 * 4.0 / 3.0 * M_PI * 1e-9;
    for (auto method : {rfb::VoidageMethod::Centre, rfb::VoidageMethod::Divided}) {
        rfb::SolidVolumeTally tally;
        rfb::depositSolidVolume(grid, method, centres, radii, tally);
        const double inside = std::accumulate(tally.solidVolume.begin(), tally.solidVolume.end(), 0.0);
        EXPECT_NEAR(inside + tally.outsideVolume, total, 1e-13 * total);
        long expectedOutside = 1;  // centre: the lost particle
        if (method == rfb::VoidageMethod::Divided) {
            expectedOutside = 24;  // all parts of the lost one, plus the straddler's parts past R
            for (const Vector3& part : rfb::dividedSphereCentroids()) {
                const Vector3 q = Vector3{0.0, 0.0, 0.0598} + part * 0.001;
                if (std::hypot(q.x, q.z) > 0.06) ++expectedOutside;
            }
            EXPECT_EQ(expectedOutside, 24 + 12);  // its 12 octant parts on the outer side
        }
        EXPECT_EQ(tally.outsideParts, expectedOutside);
    }
}

TEST(Voidage, split_deposits_add_up_like_one_rank)
{
    // Two "ranks" with half the particles each, summed: the same solid volume per cell.
    const rfb::CylindricalGrid grid = paperAnnulus();
    std::vector<double> radii;
    const auto centres = bedParticles(2000, radii);
    rfb::SolidVolumeTally all, a, b;
    rfb::depositSolidVolume(grid, rfb::VoidageMethod::Divided, centres, radii, all);
    const std::vector<Vector3> ca(centres.begin(), centres.begin() + 1000), cb(centres.begin() + 1000, centres.end());
    const std::vector<double> ra(radii.begin(), radii.begin() + 1000), rb(radii.begin() + 1000, radii.end());
    rfb::depositSolidVolume(grid, rfb::VoidageMethod::Divided, ca, ra, a);
    rfb::depositSolidVolume(grid, rfb::VoidageMethod::Divided, cb, rb, b);
    for (int c = 0; c < grid.cellCount(); ++c)
        EXPECT_NEAR(a.solidVolume[c] + b.solidVolume[c], all.solidVolume[c], 1e-20);
}

TEST(Voidage, divided_sphere_parts_have_the_sphere_centroid_and_volume)
{
    const auto& parts = rfb::dividedSphereCentroids();
    ASSERT_EQ(parts.size(), 24u);
    Vector3 sum;
    for (const auto& p : parts) sum += p;
    EXPECT_NEAR(rfb::norm(sum), 0.0, 1e-15);
    // Second moment: mean |x|^2 of the part centroids is below the sphere's 3/5.
    double second = 0.0;
    for (const auto& p : parts) second += rfb::dot(p, p) / parts.size();
    EXPECT_LT(second, 0.6);
}

TEST(Voidage, lower_bound_is_counted_when_it_bites)
{
    const rfb::CartesianGrid grid(rfb::GradedAxis::uniform(0, 0.01, 1), rfb::GradedAxis::uniform(0, 0.01, 1),
                                  rfb::GradedAxis::uniform(0, 0.01, 2));
    const std::vector<double> solid = {0.45e-6 * 0.5, 0.1e-6 * 0.5};
    const rfb::VoidageField field = rfb::voidageFromSolid(grid, solid, 0.6);
    EXPECT_EQ(field.boundedCells, 1);
    EXPECT_DOUBLE_EQ(field.voidage[0], 0.6);
    EXPECT_NEAR(field.voidage[1], 0.9, 1e-12);
}

// The periodic slice (6 mm deep, cyclic front and back, one axial cell as in the cases): the
// divided parts of a particle at the periodic face go to the cells on the other side. Before the
// grid wrapped its axial coordinate they fell outside the mesh, 6 % of the slice's solid volume
// (a packed bed then looked 6 % looser to the gas: docs/verification-coupling.md).
TEST(Voidage, divided_parts_across_a_periodic_face_stay_in_the_slice)
{
    const Vector3 atFace{0.055, 0.0028, 0.0};  // 0.2 mm inside the back face, radius 1 mm
    const std::vector<Vector3> centres{atFace};
    const std::vector<double> radii{0.001};
    const double volume = 4.0 / 3.0 * M_PI * 1e-9;
    for (const bool periodic : {false, true}) {
        rfb::GradedAxis axial = rfb::GradedAxis::uniform(-0.003, 0.003, 2);
        axial.setPeriodic(periodic);
        const rfb::CylindricalGrid slice({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, rfb::GradedAxis::graded(0.02, 0.06, 12, 0.5),
                                         30, axial);
        rfb::SolidVolumeTally tally;
        depositSolidVolume(slice, rfb::VoidageMethod::Divided, centres, radii, tally);
        const double inCells = std::accumulate(tally.solidVolume.begin(), tally.solidVolume.end(), 0.0);
        EXPECT_NEAR(inCells + tally.outsideVolume, volume, 1e-12 * volume);
        if (periodic) {
            EXPECT_EQ(tally.outsideParts, 0);
            // the parts beyond the back face are in the front axial cell
            const int front = slice.locate({atFace.x, -0.0029, atFace.z});
            EXPECT_GT(tally.solidVolume[front], 0.0);
        } else {
            EXPECT_GT(tally.outsideParts, 0);  // counted, as a wall would have them
        }
    }
}
