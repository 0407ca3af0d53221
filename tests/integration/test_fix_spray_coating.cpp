// fix spray/coating: counts, conservation and shadowing against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "RotatingFrame.h"
#include "liggghts_session.h"

using rfb::Vector3;
using rfbtest::LiggghtsSession;

namespace {
const char* paperCone = "cone apex 0 0 0 axis 0 0 1 height 0.048 halfangle 30";
enum { COATING = 0, PASSES, TIME_IN_ZONE, LAST_EXIT, IN_ZONE };
enum { MEAN = 0, STD, CV, UNCOATED, CIRCULATION, ENTRIES, IN_ZONE_NOW, DEPOSITED, SPRAYED, OVERSPRAY };
}  // namespace

TEST(FixSprayCoating, straight_path_count_equals_analytic_chord_count)
{
    LiggghtsSession session;
    session.paperSetup(0.1);
    const double z = 0.02, speed = 0.7, dt = rfbtest::timeStep, x0 = -0.03;
    session.addParticle(1, {x0, 0, z}, {speed, 0, 0});
    session.commands({"fix integrate all nve/sphere",
                      std::string("fix spray all spray/coating ") + paperCone, "run 6000"});
    const double halfChord = z * std::tan(M_PI / 6);
    // Analytic count: step ends inside the chord, chord / (v dt) +- 1.
    const double expected = 2 * halfChord / (speed * dt);
    const double count = session.fixPerAtom("spray", 1, COATING);
    EXPECT_NEAR(count, expected, 1.0);
    EXPECT_EQ(session.fixPerAtom("spray", 1, PASSES), 1.0);
    EXPECT_NEAR(session.fixPerAtom("spray", 1, TIME_IN_ZONE), count * dt, 1e-12);
    EXPECT_NEAR(session.fixPerAtom("spray", 1, LAST_EXIT), (halfChord - x0) / speed, 2 * dt);
    EXPECT_EQ(session.fixVector("spray", ENTRIES), 1.0);
    EXPECT_EQ(session.fixVector("spray", UNCOATED), 0.0);
}

TEST(FixSprayCoating, co_rotating_particle_passes_the_turning_cone_once_per_revolution)
{
    // A particle at rest in the frame sees the lab cone come by every revolution: inside
    // for 60 of 360 degrees (half-angle 30), out for the other 300.
    LiggghtsSession session;
    session.paperSetup(0.1);
    const double omega = rfbtest::omegaForG(10.0), dt = rfbtest::timeStep;
    session.addParticle(1, {0.0, 0.0, 0.03}, {0, 0, 0});
    session.commands({"fix integrate all nve/sphere",
                      "fix frame all rotating/frame omega 0 " + rfbtest::number(omega) + " 0 centrifugal no coriolis no",
                      std::string("fix spray all spray/coating ") + paperCone + " frame frame"});
    const double period = 2 * M_PI / omega;
    const int steps = static_cast<int>(3.5 * period / dt);
    session.command("run " + std::to_string(steps));
    const double perPass = (M_PI / 3) / (omega * dt);
    const double passes = session.fixPerAtom("spray", 1, PASSES);
    EXPECT_EQ(passes, 4.0);  // starts inside, then three more
    EXPECT_NEAR(session.fixPerAtom("spray", 1, COATING), 3.5 * perPass, 4.0);
    EXPECT_NEAR(session.fixVector("spray", CIRCULATION), period * 5.0 / 6.0, 2 * dt);
}

TEST(FixSprayCoating, particle_at_rest_in_lab_stays_in_turning_cone)
{
    LiggghtsSession session;
    session.paperSetup(0.1);
    const double omega = rfbtest::omegaForG(10.0);
    const rfb::RotatingFrame frame({0, omega, 0}, {0, 0, 0});
    const Vector3 x0{0.003, 0.0, 0.03};
    session.addParticle(1, x0, -rfb::cross(frame.omega(), x0));
    session.commands({"fix integrate all nve/sphere",
                      "fix frame all rotating/frame omega 0 " + rfbtest::number(omega) + " 0",
                      std::string("fix spray all spray/coating ") + paperCone + " frame frame",
                      "run 5000"});
    EXPECT_EQ(session.fixPerAtom("spray", 1, COATING), 5000.0);
    EXPECT_EQ(session.fixPerAtom("spray", 1, PASSES), 1.0);
}

TEST(FixSprayCoating, flux_model_conserves_sprayed_mass_to_round_off)
{
    LiggghtsSession session;
    session.paperSetup(0.1);
    // Three particles in the zone, one that leaves it, one never in.
    session.addParticle(1, {0, 0, 0.01}, {0, 0, 0});
    session.addParticle(2, {0.003, 0.0, 0.02}, {0, 0, 0});
    session.addParticle(3, {0, 0.004, 0.03}, {0, 0, 0});
    session.addParticle(4, {0, -0.006, 0.04}, {0, 0, 0});
    session.addParticle(5, {0.05, 0.05, -0.05}, {0, 0, 0});
    session.setVelocity(4, {0, 0, 0.5});
    const double rate = 2.5e-4;
    session.commands({"fix integrate all nve/sphere",
                      std::string("fix spray all spray/coating ") + paperCone + " model flux 2.5e-4",
                      "run 3000"});
    const double sprayed = rate * 3000 * rfbtest::timeStep;
    EXPECT_NEAR(session.fixVector("spray", SPRAYED), sprayed, 1e-12 * sprayed);
    EXPECT_NEAR(session.fixVector("spray", DEPOSITED), sprayed, 1e-12 * sprayed);
    EXPECT_EQ(session.fixPerAtom("spray", 5, COATING), 0.0);
    EXPECT_NEAR(session.fixPerAtom("spray", 1, COATING), session.fixPerAtom("spray", 2, COATING), 1e-18);
    EXPECT_GT(session.fixPerAtom("spray", 1, COATING), session.fixPerAtom("spray", 4, COATING));
}

TEST(FixSprayCoating, shadow_model_leaves_hidden_particle_dry)
{
    LiggghtsSession session;
    session.paperSetup(0.1);
    session.addParticle(1, {0, 0, 0.010}, {0, 0, 0});   // near the nozzle
    session.addParticle(2, {0, 0, 0.030}, {0, 0, 0});   // right behind it
    session.addParticle(3, {0.012, 0, 0.030}, {0, 0, 0});  // in the open
    session.commands({"fix integrate all nve/sphere",
                      std::string("fix spray all spray/coating ") + paperCone + " model shadow 1e-4 20000",
                      "run 100"});
    EXPECT_EQ(session.fixPerAtom("spray", 2, COATING), 0.0);
    EXPECT_GT(session.fixPerAtom("spray", 1, COATING), 0.0);
    EXPECT_GT(session.fixPerAtom("spray", 3, COATING), 0.0);
    // Ray-weighted areas: the particle at 1 cm intercepts ~9x the rays of the one at 3 cm.
    const double ratio = session.fixPerAtom("spray", 1, COATING) / session.fixPerAtom("spray", 3, COATING);
    EXPECT_GT(ratio, 7.0);
    // Rays that meet nobody are overspray: deposited + overspray = sprayed, to round-off.
    const double sprayed = 1e-4 * 100 * rfbtest::timeStep;
    EXPECT_NEAR(session.fixVector("spray", SPRAYED), sprayed, 1e-12 * sprayed);
    EXPECT_GT(session.fixVector("spray", OVERSPRAY), 0.5 * sprayed);
    EXPECT_NEAR(session.fixVector("spray", DEPOSITED) + session.fixVector("spray", OVERSPRAY), sprayed,
                1e-12 * sprayed);
}

TEST(FixSprayCoating, file_writes_csv_time_series)
{
    const std::string path = rfbtest::temporaryPath("coating.csv");
    {
        LiggghtsSession session;
        session.paperSetup(0.1);
        session.addParticle(1, {0, 0, 0.01}, {0, 0, 0});
        session.addParticle(2, {0.05, 0, -0.05}, {0, 0, 0});
        session.commands({"fix integrate all nve/sphere",
                          std::string("fix spray all spray/coating ") + paperCone + " file " + path + " every 10",
                          "run 100"});
    }
    std::ifstream in(path);
    std::string header, line, last;
    std::getline(in, header);
    int rows = 0;
    while (std::getline(in, line)) { ++rows; last = line; }
    std::remove(path.c_str());
    EXPECT_EQ(header.rfind("step,time,meanCoating,stdCoating,Cv,uncoatedFraction", 0), 0u);
    EXPECT_EQ(rows, 10);
    // step 100: C_m = 100 and 0 -> mean 50, std 50, Cv 1, half never coated.
    EXPECT_EQ(last.rfind("100,0.0015,50,50,1,0.5,", 0), 0u) << last;
}

TEST(FixSprayCoating, start_keyword_counts_only_the_steps_after_the_spray_opens)
{
    // A particle at rest in the zone for 100 steps of dt = 1.5e-5 s; the spray opens at 40 dt:
    // the steps ending at t >= 40 dt count, 61 of them.
    LiggghtsSession session;
    session.paperSetup(0.1);
    session.addParticle(1, {0, 0, 0.01}, {0, 0, 0});
    const double dt = rfbtest::timeStep;
    std::ostringstream start;
    start.precision(17);
    start << 39.5 * dt;  // half a step early: t = k dt is not exact in floating point
    session.commands({"fix integrate all nve/sphere",
                      std::string("fix spray all spray/coating ") + paperCone + " start " + start.str(),
                      "run 100"});
    EXPECT_EQ(session.fixPerAtom("spray", 1, COATING), 61.0);
    EXPECT_EQ(session.fixPerAtom("spray", 1, PASSES), 1.0);
    EXPECT_NEAR(session.fixPerAtom("spray", 1, TIME_IN_ZONE), 61 * dt, 1e-12);
}
