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
enum { MEAN = 0, STD, CV, UNCOATED, CIRCULATION, ENTRIES, IN_ZONE_NOW, DEPOSITED, SPRAYED, OVERSPRAY, SECONDS,
       FULL_PASSES, TESTED_PER_STEP };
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

namespace {
// A cloud of particles crossing the paper's cone in free flight while the cone turns (frame
// fix with both terms off: straight lab-free paths, a turning zone), with neighbour-list builds
// on the way. Returns every particle's five columns and the vector's physics entries.
struct CloudResult {
    std::vector<double> perAtom, vector;
    double fullPasses = 0.0, testedPerStep = 0.0;
};

CloudResult runCloud(const std::string& sprayOptions, int particles, int steps, double speed = 0.6,
                     bool turning = true)
{
    LiggghtsSession session;
    session.paperSetup(0.1);
    unsigned seed = 4242u;
    auto uniform = [&seed]() { seed = seed * 1103515245u + 12345u; return (seed >> 8) / 16777216.0; };
    // a jittered lattice (8 mm apart, at least 4 mm between centres) around the cone: 10 x 10
    // in x, y and as many layers in z as needed, from just below the apex to above the base;
    // speeds up to `speed` m/s: particles cross the cone's surface, base and apex both ways
    for (int tag = 1; tag <= particles; ++tag) {
        const int k = tag - 1;
        const Vector3 node{0.008 * (k % 10 - 4.5), 0.008 * ((k / 10) % 10 - 4.5), 0.008 * (k / 100) - 0.004};
        const Vector3 jitter{uniform() - 0.5, uniform() - 0.5, uniform() - 0.5};
        const Vector3 v{2 * uniform() - 1, 2 * uniform() - 1, 2 * uniform() - 1};
        session.addParticle(tag, node + jitter * 0.004, v * speed);
    }
    const double omega = rfbtest::omegaForG(10.0);
    session.commands({"fix integrate all nve/sphere",
                      "fix frame all rotating/frame omega 0 " + rfbtest::number(omega) + " 0 centrifugal no coriolis no",
                      std::string("fix spray all spray/coating ") + paperCone + (turning ? " frame frame " : " ") + sprayOptions,
                      "thermo 7", "run " + std::to_string(steps / 2), "run " + std::to_string(steps - steps / 2) + " pre no"});
    CloudResult r;
    for (int tag = 1; tag <= particles; ++tag)
        for (int c = COATING; c <= IN_ZONE; ++c) r.perAtom.push_back(session.fixPerAtom("spray", tag, c));
    for (int k = MEAN; k <= OVERSPRAY; ++k) r.vector.push_back(session.fixVector("spray", k));
    r.fullPasses = session.fixVector("spray", FULL_PASSES);
    r.testedPerStep = session.fixVector("spray", TESTED_PER_STEP);
    return r;
}
}  // namespace

TEST(FixSprayCoating, skip_changes_nothing_and_tests_few_particles)
{
    // The candidate list is exact: with it every count, time and statistic is the same to the
    // bit as when every particle is tested every step. And it must save work: most steps test a
    // short list, not all particles (else the skip is broken the other way).
    // A turning cone with fast particles (0.6 m/s: a neighbour build every 30 steps or so) and
    // slow ones (6 mm/s: few builds, the cone's turning sets when the list is renewed).
    // And a fixed cone with particles at 3 m/s: only the neighbour builds renew the list.
    const int n = 600;
    struct Case { double speed; bool turning; int steps; };
    for (const Case c : {Case{0.6, true, 3000}, Case{0.006, true, 3000}, Case{3.0, false, 1000}}) {
        const double speed = c.speed;
        const CloudResult all = runCloud("skip no", n, c.steps, speed, c.turning);
        const CloudResult skip = runCloud("skip yes", n, c.steps, speed, c.turning);
        ASSERT_EQ(all.perAtom.size(), skip.perAtom.size());
        int differ = 0;
        for (size_t k = 0; k < all.perAtom.size(); ++k) differ += all.perAtom[k] != skip.perAtom[k];
        EXPECT_EQ(differ, 0) << speed << " m/s";
        for (size_t k = 0; k < all.vector.size(); ++k)
            EXPECT_EQ(all.vector[k], skip.vector[k]) << speed << " m/s: entry " << k + 1;
        EXPECT_GT(all.vector[ENTRIES], 50.0);  // the cloud does cross the zone
        EXPECT_EQ(all.fullPasses, 1.0);
        EXPECT_EQ(all.testedPerStep, n);
        EXPECT_LT(skip.fullPasses, 0.3);  // at 3 m/s a build every 4 steps
        EXPECT_GT(skip.fullPasses, 0.0);
        EXPECT_LT(skip.testedPerStep, 0.4 * n);
    }
}

TEST(FixSprayCoating, flux_sum_every_n_steps_equals_the_per_step_sum_to_the_bit)
{
    // reduce N settles the flux model's shares once per N steps (and at every output, build and
    // run end); the shares are added in step order, so the result is the per-step one exactly,
    // and deposited + overspray = sprayed holds as before.
    const int n = 100, steps = 2000;  // one layer: the zone is empty at times (overspray)
    const CloudResult perStep = runCloud("skip no model flux 2.5e-4 reduce 1", n, steps);
    for (const char* options : {"skip yes model flux 2.5e-4", "skip yes model flux 2.5e-4 reduce 5",
                                "skip no model flux 2.5e-4 reduce 64"}) {
        const CloudResult batched = runCloud(options, n, steps);
        int differ = 0;
        for (size_t k = 0; k < perStep.perAtom.size(); ++k) differ += perStep.perAtom[k] != batched.perAtom[k];
        EXPECT_EQ(differ, 0) << options;
        for (size_t k = 0; k < perStep.vector.size(); ++k)
            EXPECT_EQ(perStep.vector[k], batched.vector[k]) << options << ": entry " << k + 1;
    }
    const double sprayed = 2.5e-4 * steps * rfbtest::timeStep;
    EXPECT_NEAR(perStep.vector[SPRAYED], sprayed, 1e-12 * sprayed);
    EXPECT_GT(perStep.vector[DEPOSITED], 0.1 * sprayed);
    EXPECT_GT(perStep.vector[OVERSPRAY], 0.0);
    EXPECT_NEAR(perStep.vector[DEPOSITED] + perStep.vector[OVERSPRAY], sprayed, 1e-12 * sprayed);
}

TEST(FixSprayCoating, skip_is_off_without_a_displacement_bound)
{
    // neigh_modify delay 10: LIGGGHTS checks the displacement only every 10 steps, so nothing
    // bounds how far a particle moved since the last build: every step tests every particle.
    LiggghtsSession session;
    session.paperSetup(0.1);
    session.addParticle(1, {0, 0, 0.01}, {0, 0, 0});
    session.addParticle(2, {0.05, 0, -0.05}, {0, 0, 0});
    session.commands({"neigh_modify delay 10", "fix integrate all nve/sphere",
                      std::string("fix spray all spray/coating ") + paperCone, "run 50"});
    EXPECT_EQ(session.fixVector("spray", FULL_PASSES), 1.0);
    EXPECT_EQ(session.fixVector("spray", TESTED_PER_STEP), 2.0);
    EXPECT_GT(session.fixVector("spray", SECONDS), 0.0);  // the fix's own timer ran
}
