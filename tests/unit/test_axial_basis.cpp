// The axial basis of the held gas force (coupling/AxialBasis.h) against hand-worked cases.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "AxialBasis.h"

using rfb::AxialBasis;
using rfb::Vector3;

namespace {
void expectNear(const Vector3& a, const Vector3& b, double tol)
{
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}
}  // namespace

// The RFB's axis is +y through the origin: at (x, z) = (0, 0.05) the radial direction is +z and
// the tangential one e_y x e_z = +x, the direction omega x r of a vessel turning about +y.
TEST(AxialBasis, vessel_axis_gives_the_cylindrical_directions)
{
    const AxialBasis b({0, 2.0, 0}, {0, 0, 0}, {0, 0.001, 0.05});
    expectNear(b.radial(), {0, 0, 1}, 1e-15);
    expectNear(b.tangential(), {1, 0, 0}, 1e-15);
    expectNear(b.axial(), {0, 1, 0}, 1e-15);
    const Vector3 omega{0, 40.0, 0}, r{0, 0, 0.05};
    expectNear(b.tangential() * (40.0 * 0.05), rfb::cross(omega, r), 1e-15);
}

// Components and back are the identity; the components of a radial force are (-F, 0, 0).
TEST(AxialBasis, components_round_trip_and_name_the_radial_part)
{
    const AxialBasis b({0.3, -1.0, 0.2}, {0.01, 0.02, -0.03}, {0.04, 0.0, 0.05});
    const Vector3 f{1.5e-4, -2.0e-4, 3.0e-4};
    expectNear(b.vector(b.components(f)), f, 1e-19);
    expectNear(b.components(b.radial() * -5.0e-4), {-5.0e-4, 0, 0}, 1e-19);
    EXPECT_NEAR(rfb::dot(b.radial(), b.axial()), 0.0, 1e-15);
    EXPECT_NEAR(rfb::norm(b.tangential()), 1.0, 1e-15);
}

// What the hold is for: an inward force set at angle 0 and held for a particle that has since
// travelled an angle d round the axis. In Cartesian components it gains a tangential part
// F sin d along the motion (a torque the gas never gave); held in the axial basis it stays
// inward with no tangential part.
TEST(AxialBasis, held_force_turns_with_the_particle)
{
    const Vector3 axis{0, 1, 0}, origin{0, 0, 0};
    const double r = 0.054, d = 0.003, F = 5.6e-4;  // 10 G: omega 40.4 rad/s x 5 steps x 1.5e-5 s = 0.003
    const Vector3 p0{0, 0, r}, p1{r * std::sin(d), 0, r * std::cos(d)};  // turned by d about +y
    const AxialBasis at0(axis, origin, p0), at1(axis, origin, p1);
    const Vector3 setForce = at0.radial() * -F;
    EXPECT_NEAR(at1.components(setForce).y, F * std::sin(d), 1e-12 * F);  // Cartesian hold: forward push
    const Vector3 held = at1.vector(at0.components(setForce));
    expectNear(at1.components(held), {-F, 0, 0}, 1e-15 * F);
    // the torque about the axis is the one the gas gave (zero for a radial force)
    EXPECT_NEAR(rfb::dot(rfb::cross(p1, held), axis), 0.0, 1e-18);
}

// On the axis the radial direction is a fixed perpendicular, the same each time.
TEST(AxialBasis, point_on_the_axis_takes_a_fixed_perpendicular)
{
    const AxialBasis a({0, 1, 0}, {0, 0, 0}, {0, 0.002, 0}), b({0, 1, 0}, {0, 0, 0}, {0, -0.001, 0});
    expectNear(a.radial(), b.radial(), 0.0);
    EXPECT_NEAR(rfb::dot(a.radial(), a.axial()), 0.0, 1e-15);
    EXPECT_NEAR(rfb::norm(a.radial()), 1.0, 1e-15);
}

TEST(AxialBasis, zero_axis_is_refused)
{
    EXPECT_THROW(AxialBasis({0, 0, 0}, {0, 0, 0}, {1, 0, 0}), std::invalid_argument);
}

// The per-particle path (an axis made unit once) gives the basis of the original formula to the
// bit: radial = (offset - a (offset . a)) / r where r > 1e-12 (|offset| + 1), a = axis / |axis|;
// points from the RFB's radii down to the axis' rounding, and on it. The fix's trajectories (and
// the golden coupled outputs) rest on it.
TEST(AxialBasis, unit_axis_path_is_the_formula_to_the_bit)
{
    const Vector3 axes[] = {{0, 1, 0}, {0, 2.0, 0}, {0.3, -1.0, 0.2}, {1e-3, 5.0, -2e-3}};
    const Vector3 origin{0.01, -0.02, 0.003};
    unsigned state = 12345u;
    auto uniform = [&state]() { state = state * 1664525u + 1013904223u; return (state >> 8) * (1.0 / 16777216.0) - 0.5; };
    for (const Vector3& axis : axes) {
        const rfb::UnitAxis unit(axis);
        const Vector3 a = axis / rfb::norm(axis);
        for (int k = 0; k < 2000; k++) {
            const double scale = std::pow(10.0, -14.0 * (k % 8) / 7.0) * 0.12;  // 0.12 m down to 1e-15 m off the axis
            const Vector3 along = a * (0.05 * uniform());
            const Vector3 point = origin + along + Vector3{uniform(), uniform(), uniform()} * scale;
            const AxialBasis viaUnit(unit, origin, point), viaAxis(axis, origin, point);
            const Vector3 offset = point - origin;
            const Vector3 radial = offset - a * rfb::dot(offset, a);
            const double r = rfb::norm(radial);
            for (const AxialBasis* b : {&viaUnit, &viaAxis}) {
                EXPECT_EQ(b->axial().x, a.x); EXPECT_EQ(b->axial().y, a.y); EXPECT_EQ(b->axial().z, a.z);
                if (r > 1e-12 * (rfb::norm(offset) + 1.0)) {
                    const Vector3 e = radial / r;
                    ASSERT_EQ(b->radial().x, e.x) << "point " << k;
                    ASSERT_EQ(b->radial().y, e.y) << "point " << k;
                    ASSERT_EQ(b->radial().z, e.z) << "point " << k;
                } else {
                    EXPECT_NEAR(rfb::dot(b->radial(), a), 0.0, 1e-15);  // the fixed perpendicular
                }
            }
            EXPECT_EQ(viaUnit.radial().x, viaAxis.radial().x);
            EXPECT_EQ(viaUnit.tangential().z, viaAxis.tangential().z);
        }
    }
    EXPECT_THROW(rfb::UnitAxis({0, 0, 0}), std::invalid_argument);
}
