// Frame kernels against closed-form solutions.
#include <gtest/gtest.h>

#include <cmath>

#include "RotatingFrame.h"

using rfb::FreeFlight;
using rfb::RotatingFrame;
using rfb::Vector3;

namespace {
constexpr double vesselRadius = 0.06;   // paper Table 1
constexpr double dt = 1.5e-5;           // paper, DEM time step
double omegaForG(double g) { return std::sqrt(g * 9.81 / vesselRadius); }

double distance(const Vector3& a, const Vector3& b) { return rfb::norm(a - b); }

// The references are written here, not taken from RotatingFrame: a lab point seen from a frame
// that turns at omega (unit axis k, rate w) about `origin` is turned by -w t (Rodrigues).
Vector3 turned(const Vector3& v, const Vector3& k, double angle)
{
    return v * std::cos(angle) + rfb::cross(k, v) * std::sin(angle) + k * (rfb::dot(k, v) * (1 - std::cos(angle)));
}
Vector3 labPointSeenFromFrame(const Vector3& p, const Vector3& omega, const Vector3& origin, double t)
{
    const double w = rfb::norm(omega);
    return origin + turned(p - origin, omega / w, -w * t);
}
// 0.5 |v|^2 - 0.5 |w x r|^2: conserved by free flight in the frame.
double jacobi(const Vector3& omega, const Vector3& origin, const Vector3& x, const Vector3& v)
{
    const Vector3 s = rfb::cross(omega, x - origin);
    return 0.5 * rfb::dot(v, v) - 0.5 * rfb::dot(s, s);
}
}  // namespace

TEST(RotatingFrame, omega_for_paper_gravity_levels)
{
    EXPECT_NEAR(omegaForG(10.0), 40.4, 0.05);  // docs/design.md#derived-numbers: 10 G -> 40.4 rad/s
    EXPECT_NEAR(omegaForG(40.0), 80.9, 0.05);
}

TEST(RotatingFrame, free_flight_matches_lab_straight_line_seen_from_frame)
{
    const RotatingFrame frame({0, 40.0, 0}, {0.01, 0, -0.02});
    const Vector3 x0{0.03, 0.01, 0.02}, v0{0.5, -0.2, 1.0};
    const Vector3 labVelocity = v0 + rfb::cross(Vector3{0, 40.0, 0}, x0 - Vector3{0.01, 0, -0.02});
    Vector3 x = x0, v = v0;
    const FreeFlight flight(frame, dt);
    const int steps = 5000;
    for (int i = 0; i < steps; ++i) flight.advance(x, v);
    const double t = steps * dt;
    const Vector3 expected = labPointSeenFromFrame(x0 + labVelocity * t, {0, 40.0, 0}, {0.01, 0, -0.02}, t);
    EXPECT_LT(distance(x, expected), 1e-12) << "x=" << x.x << "," << x.y << "," << x.z;
}

TEST(RotatingFrame, coriolis_only_conserves_kinetic_energy_over_1e5_steps)
{
    const RotatingFrame frame({0, 0, omegaForG(40.0)}, {0, 0, 0}, false, true);
    Vector3 x{0.05, 0, 0}, v{1.3, -2.1, 0.4};
    const double energy0 = 0.5 * rfb::dot(v, v);
    const FreeFlight flight(frame, dt);
    for (int i = 0; i < 100000; ++i) flight.advance(x, v);
    const double drift = std::fabs(0.5 * rfb::dot(v, v) - energy0) / energy0;
    EXPECT_LT(drift, 1e-12) << "relative kinetic energy drift " << drift;
}

TEST(RotatingFrame, coriolis_only_advance_matches_analytic_helix)
{
    // Velocity turns at -2|w| about the axis; the position traces the matching circle.
    const double w = 10.0;
    const RotatingFrame frame({0, 0, w}, {0, 0, 0}, false, true);
    Vector3 x{0, 0, 0}, v{1, 0, 0.5};
    const FreeFlight flight(frame, dt);
    const int steps = 20000;
    for (int i = 0; i < steps; ++i) flight.advance(x, v);
    const double t = steps * dt, spin = -2 * w;
    const Vector3 expected{std::sin(spin * t) / spin, (1 - std::cos(spin * t)) / spin, 0.5 * t};
    EXPECT_LT(distance(x, expected), 1e-12);
}

TEST(RotatingFrame, centrifugal_only_conserves_jacobi_integral_without_secular_drift)
{
    const RotatingFrame frame({0, 0, 5.0}, {0, 0, 0}, true, false);
    Vector3 x{0.01, 0.002, 0}, v{-0.01, 0.03, 0.1};
    const double jacobi0 = jacobi({0, 0, 5.0}, {}, x, v);
    const FreeFlight flight(frame, dt);
    for (int i = 0; i < 20000; ++i) flight.advance(x, v);
    EXPECT_NEAR(jacobi({0, 0, 5.0}, {}, x, v), jacobi0, 1e-12 * std::fabs(jacobi0) + 1e-15);
}

TEST(RotatingFrame, lab_gravity_rides_exactly_in_the_complete_frame)
{
    // A particle released at rest in the lab falls on a lab parabola; seen from the frame.
    const RotatingFrame frame({0, omegaForG(10.0), 0}, {0, 0, 0});
    const Vector3 gLab{0, 0, -9.81};
    Vector3 x0{0.04, 0, 0.01};
    Vector3 x = x0, v = -rfb::cross(frame.omega(), x0);
    const FreeFlight flight(frame, dt);
    double angle = 0.0;
    const int steps = 10000;
    for (int i = 0; i < steps; ++i) {
        flight.advance(x, v, turned(gLab, {0, 1, 0}, -angle));  // lab gravity seen from the frame
        angle += frame.rate() * dt;
    }
    const double t = steps * dt;
    const Vector3 expected = labPointSeenFromFrame(x0 + gLab * (0.5 * t * t), frame.omega(), {}, t);
    EXPECT_LT(distance(x, expected), 1e-12 * vesselRadius * 1e3);
}

TEST(RotatingFrame, spin_turns_backwards_with_the_frame)
{
    const RotatingFrame frame({0, 0, 2.0}, {0, 0, 0});
    const FreeFlight flight(frame, 0.25 * M_PI);  // quarter of a half turn: -pi/2
    const Vector3 s = flight.turnSpin({1, 0, 0});
    EXPECT_NEAR(s.x, 0.0, 1e-15);
    EXPECT_NEAR(s.y, -1.0, 1e-15);
}

TEST(RotatingFrame, accelerations_have_textbook_directions)
{
    const RotatingFrame frame({0, 0, 3.0}, {0, 0, 0});
    const Vector3 a = frame.centrifugalAcceleration({0.1, 0, 0.7});
    EXPECT_NEAR(a.x, 0.9, 1e-14);  // w^2 r outward, none along the axis
    EXPECT_NEAR(a.z, 0.0, 1e-14);
    const Vector3 c = frame.coriolisAcceleration({1, 0, 0});
    EXPECT_NEAR(c.y, -6.0, 1e-14);  // -2 w x v
}

TEST(RotatingFrame, complete_frame_jacobi_integral_has_no_secular_drift)
{
    // Free flight with both terms on: the Jacobi integral is exact; the only error left is
    // the rounding of the step rotation, ~1e-16 per step.
    const RotatingFrame frame({0, omegaForG(10.0), 0}, {0, 0, 0});
    Vector3 x{0.05, 0.01, 0.002}, v{0.3, -0.1, 0.2};
    const double jacobi0 = jacobi(frame.omega(), {}, x, v);
    const FreeFlight flight(frame, dt);
    for (int i = 0; i < 10000; ++i) flight.advance(x, v);  // the particle flies off and back
    const double drift = std::fabs(jacobi(frame.omega(), {}, x, v) - jacobi0) / std::fabs(jacobi0);
    EXPECT_LT(drift, 1e-11) << "relative Jacobi drift " << drift;
}

TEST(RotatingFrame, lab_to_frame_turns_by_minus_angle_about_a_tilted_axis)
{
    // The kernel's transforms against Rodrigues' formula written above, for an axis that is not
    // a coordinate axis (the fix's tests all turn about y).
    const Vector3 omega{3.0, -1.0, 2.0}, origin{0.01, -0.02, 0.03};
    const RotatingFrame frame(omega, origin);
    const double angle = 2.3, t = angle / rfb::norm(omega);
    const Vector3 p{0.05, 0.01, -0.04}, v{0.3, -0.7, 0.2};
    EXPECT_LT(distance(frame.labPointToFrame(p, angle), labPointSeenFromFrame(p, omega, origin, t)), 1e-15);
    EXPECT_LT(distance(frame.labToFrame(v, angle), turned(v, omega / rfb::norm(omega), -angle)), 1e-15);
    EXPECT_LT(distance(frame.framePointToLab(frame.labPointToFrame(p, angle), angle), p), 1e-15);
}
