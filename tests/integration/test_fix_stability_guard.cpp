// fix stability/guard inside LIGGGHTS: what it reports (the vibration period of paper eq. 17,
// dt / T_d, the deepest particle-particle overlap) against values computed here, on the
// paper's contact law (liggghts_session.h). Its stops and warnings, which end the process, are
// cases of tests/bad_input/cases.txt (guard_*).
#include <gtest/gtest.h>

#include <cmath>

#include "liggghts_session.h"

using rfb::Vector3;
using rfbtest::LiggghtsSession;

namespace {

void twoParticles(LiggghtsSession& s, double gap, double speed)
{
    s.paperSetup(0.01);
    s.addParticle(1, {-0.5 * (rfbtest::diameter + gap), 0, 0}, {speed, 0, 0});
    s.addParticle(2, {0.5 * (rfbtest::diameter + gap), 0, 0}, {-speed, 0, 0});
    s.command("fix integrate all nve/sphere");
}

}  // namespace

TEST(FixStabilityGuard, reports_the_paper_vibration_period_and_time_step_ratio)
{
    LiggghtsSession s;
    twoParticles(s, 0.001, 0.0);
    s.command("fix guard all stability/guard");
    s.command("run 0");
    const double period = 2 * M_PI * std::sqrt(rfbtest::particleMass() / rfbtest::stiffness);  // eq. 17
    EXPECT_NEAR(s.fixVector("guard", 0), period, 1e-12 * period);
    EXPECT_NEAR(s.fixVector("guard", 1), rfbtest::timeStep / period, 1e-12);
    EXPECT_EQ(s.fixVector("guard", 2), 0.0);  // apart
}

TEST(FixStabilityGuard, measures_a_set_overlap_exactly)
{
    LiggghtsSession s;
    twoParticles(s, -0.05 * rfbtest::diameter, 0.0);  // 5 % of d into each other
    s.command("fix guard all stability/guard");
    s.command("run 0");
    EXPECT_NEAR(s.fixVector("guard", 2), 0.05, 1e-9);
}

TEST(FixStabilityGuard, deepest_overlap_of_a_head_on_collision_is_the_damped_oscillator_peak)
{
    // two equal particles closing at 2V: the overlap x obeys m/2 x'' + gamma x' + k x = 0; its
    // peak is (2V / w0) exp(-zeta / sqrt(1 - zeta^2) atan(sqrt(1 - zeta^2) / zeta)), zeta from e
    const double speed = 1.0;
    LiggghtsSession s;
    twoParticles(s, 1e-5, speed);
    s.command("fix guard all stability/guard every 1");
    s.command("run 400");
    const double w0 = std::sqrt(rfbtest::stiffness / (0.5 * rfbtest::particleMass()));
    const double logE = std::log(rfbtest::restitution);
    const double zeta = -logE / std::sqrt(M_PI * M_PI + logE * logE);
    const double root = std::sqrt(1 - zeta * zeta);
    const double peak = 2 * speed / w0 * std::exp(-zeta / root * std::atan(root / zeta));
    // sampled every step, the largest sample lies within the step's phase w0 dt / 2 of the peak:
    // at most a fraction (w0 dt)^2 / 8 below it (4.9 % at the paper's dt = T_d / 14), never above
    const double below = 0.125 * std::pow(w0 * rfbtest::timeStep, 2);
    EXPECT_LE(s.fixVector("guard", 3), peak / rfbtest::diameter * (1 + 1e-3));
    EXPECT_GE(s.fixVector("guard", 3), peak / rfbtest::diameter * (1 - below));
    EXPECT_LT(s.fixVector("guard", 2), 1e-12);  // apart again at the end
}
