// The paper's linear spring-dashpot (Table 2, eqs. 12 and 18) in LIGGGHTS' hooke/stiffness.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "ContactParameters.h"
#include "liggghts_session.h"

using rfb::Vector3;
using rfbtest::LiggghtsSession;

namespace {

struct Collision {
    double restitution, maximumOverlap;
};

// `phase` in [0, 1): where in a time step the contact begins. At the paper's step a contact
// lasts ~5 steps, so the discrete restitution depends on it (0.88 to 0.95 for e = 0.9).
Collision headOn(double speed, double dt, double phase = 0.3)
{
    LiggghtsSession session;
    session.paperSetup(0.05);
    if (dt != rfbtest::timeStep) session.command("timestep " + rfbtest::number(dt));
    const double gap = (10.0 + phase) * speed * dt;
    session.addParticle(1, {-0.5 * (rfbtest::diameter + gap), 0, 0}, {0.5 * speed, 0, 0});
    session.addParticle(2, {0.5 * (rfbtest::diameter + gap), 0, 0}, {-0.5 * speed, 0, 0});
    session.command("fix integrate all nve/sphere");
    double closest = 1.0;
    const int steps = static_cast<int>(std::ceil(3 * gap / speed / dt + 4e-4 / dt));
    session.command("run 0");
    for (int i = 0; i < steps; ++i) {
        session.command("run 1 pre no post no");
        closest = std::min(closest, rfb::norm(session.position(2) - session.position(1)));
    }
    const double separation = session.velocity(2).x - session.velocity(1).x;
    return {separation / speed, rfbtest::diameter - closest};
}

double dampedMaximumOverlap(double speed, double effectiveMass)
{
    const double k = rfbtest::stiffness;
    const double eta = rfb::dampingFromRestitution(rfbtest::restitution, effectiveMass, k);
    const double w0 = std::sqrt(k / effectiveMass), zeta = eta / (2 * std::sqrt(k * effectiveMass));
    const double root = std::sqrt(1 - zeta * zeta);
    return speed / w0 * std::exp(-zeta / root * std::atan(root / zeta));
}

}  // namespace

TEST(ContactLaw, head_on_collision_restitution_is_paper_value)
{
    // Eq. 12 damping: the collisions of a bed start at every phase of the step; their mean
    // restitution is the paper's 0.90. At a fine step every collision gives 0.90.
    const int phases = 10;
    double sum = 0.0, lowest = 1.0, highest = 0.0;
    for (int i = 0; i < phases; ++i) {
        const double e = headOn(1.0, rfbtest::timeStep, (i + 0.5) / phases).restitution;
        sum += e;
        lowest = std::min(lowest, e);
        highest = std::max(highest, e);
    }
    EXPECT_NEAR(sum / phases, 0.90, 0.01);
    const double fine = headOn(1.0, rfbtest::timeStep / 50).restitution;
    EXPECT_NEAR(fine, 0.90, 0.003);
    std::printf("[ measured ] particle-particle restitution at dt = 1.5e-5 s: mean %.4f over %d "
                "contact phases (%.4f to %.4f); at dt/50: %.4f\n",
                sum / phases, phases, lowest, highest, fine);
}

TEST(ContactLaw, maximum_overlap_matches_eq18_and_damped_oscillator)
{
    const double speed = 4.85;  // paper: the 40 G wall speed used with eq. 18
    const double m = rfbtest::particleMass();
    // Eq. 18 is the undamped overlap for a reduced mass m; two equal particles have m/2.
    const double eq18 = rfb::maximumOverlapRatio(rfbtest::diameter, rfbtest::density,
                                                 rfbtest::stiffness, speed) * rfbtest::diameter;
    const double undampedPair = eq18 / std::sqrt(2.0);
    const double damped = dampedMaximumOverlap(speed, 0.5 * m);
    const Collision fine = headOn(speed, rfbtest::timeStep / 20);
    EXPECT_NEAR(fine.maximumOverlap, damped, 0.01 * damped);
    EXPECT_LT(fine.maximumOverlap, undampedPair);
    const Collision paper = headOn(speed, rfbtest::timeStep);
    // At the paper's step a contact lasts ~5 steps: the sampled peak may fall up to ~5 % short.
    EXPECT_LT(paper.maximumOverlap, undampedPair);
    EXPECT_GT(paper.maximumOverlap, 0.93 * damped);
    std::printf("[ measured ] delta/d at 4.85 m/s: %.4f (dt/20), %.4f (paper dt); damped analytic "
                "%.4f; eq. 18 %.4f (reduced mass m), %.4f (m/2)\n",
                fine.maximumOverlap / rfbtest::diameter, paper.maximumOverlap / rfbtest::diameter,
                damped / rfbtest::diameter, eq18 / rfbtest::diameter, undampedPair / rfbtest::diameter);
}

TEST(ContactLaw, wall_collision_restitution_uses_wall_reduced_mass)
{
    LiggghtsSession session;
    session.paperSetup(0.05);
    session.command("timestep " + rfbtest::number(rfbtest::timeStep / 50));
    session.addParticle(1, {0, 0, 0.0015}, {0, 0, -1.0});
    session.commands({"fix integrate all nve/sphere",
                      "fix floor all wall/gran model hooke/stiffness tangential history "
                      "primitive type 2 zplane 0.0 absolute_damping on", "run 20000"});
    EXPECT_NEAR(session.velocity(1).z, 0.90, 0.003);
}
