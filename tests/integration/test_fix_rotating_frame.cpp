// fix rotating/frame inside LIGGGHTS against analytic solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "RotatingFrame.h"
#include "liggghts_session.h"
#include "style_registry.h"

using rfb::Vector3;
using rfbtest::LiggghtsSession;

namespace {

std::string frameCommand(double omega, const std::string& extra = "")
{
    std::ostringstream s;
    s.precision(17);
    s << "fix frame all rotating/frame omega 0 " << omega << " 0 origin 0.001 0 -0.002 " << extra;
    return s.str();
}

// One particle, no contact, one full revolution: where is it against the lab line?
double freeParticleErrorAfterOneRevolution(double g)
{
    LiggghtsSession session;
    session.paperSetup(1.0);
    const Vector3 x0{0.05, 0.01, 0.003}, v0{0.3, 0.1, -0.2};
    session.addParticle(1, x0, v0);
    const double omega = rfbtest::omegaForG(g);
    session.commands({"fix integrate all nve/sphere", frameCommand(omega)});
    const int steps = static_cast<int>(std::lround(2 * M_PI / (omega * rfbtest::timeStep)));
    session.command("run " + std::to_string(steps));
    const rfb::RotatingFrame frame({0, omega, 0}, {0.001, 0, -0.002});
    const Vector3 u = v0 + rfb::cross(frame.omega(), x0 - frame.origin());
    const double t = steps * rfbtest::timeStep;
    const Vector3 expected = frame.labPointToFrame(x0 + u * t, omega * t);
    EXPECT_NEAR(session.fixScalar("frame"), omega * t, 1e-9);
    return rfb::norm(session.position(1) - expected);
}

}  // namespace

TEST(FixRotatingFrame, free_particle_in_rotating_frame_follows_lab_line_10G)
{
    const double error = freeParticleErrorAfterOneRevolution(10.0);
    // asked: 1e-6 R; measured 8.9e-13 R (10 G), 1.7e-13 R (40 G): 1e-10 R shows a 100x regression
    EXPECT_LT(error, 1e-10 * rfbtest::vesselRadius) << "off the lab line by " << error / rfbtest::vesselRadius << " R";
    std::printf("[ measured ] 10 G: %.3g R off the lab line after one revolution\n", error / rfbtest::vesselRadius);
}

TEST(FixRotatingFrame, free_particle_in_rotating_frame_follows_lab_line_40G)
{
    const double error = freeParticleErrorAfterOneRevolution(40.0);
    // asked: 1e-6 R; measured 8.9e-13 R (10 G), 1.7e-13 R (40 G): 1e-10 R shows a 100x regression
    EXPECT_LT(error, 1e-10 * rfbtest::vesselRadius) << "off the lab line by " << error / rfbtest::vesselRadius << " R";
    std::printf("[ measured ] 40 G: %.3g R off the lab line after one revolution\n", error / rfbtest::vesselRadius);
}

TEST(FixRotatingFrame, coriolis_only_kinetic_energy_has_no_drift_over_1e5_steps)
{
    LiggghtsSession session;
    session.paperSetup(0.5);
    const Vector3 v0{1.2, 0.0, 0.4};  // a circle of radius |v| / 2|w| about the axis
    session.addParticle(1, {0.0, 0.0, 0.0}, v0);
    session.commands({"fix integrate all nve/sphere",
                      frameCommand(rfbtest::omegaForG(40.0), "centrifugal no"), "run 100000"});
    const Vector3 v = session.velocity(1);
    const double drift = std::fabs(rfb::dot(v, v) / rfb::dot(v0, v0) - 1.0);
    EXPECT_LT(drift, 1e-12);
    std::printf("[ measured ] Coriolis only: relative kinetic energy drift %.3g over 1e5 steps\n", drift);
}

TEST(FixRotatingFrame, jacobi_integral_is_conserved_with_centrifugal_force)
{
    // Sample the Jacobi integral along 1e5 steps: no trend, only round-off.
    LiggghtsSession session;
    session.paperSetup(0.5);
    const double omega = rfbtest::omegaForG(10.0);
    const rfb::RotatingFrame frame({0, omega, 0}, {0.001, 0, -0.002});
    // Slow in the lab (0.04 m/s), so that it stays in the box for 1.5 s.
    const Vector3 x0{0.02, 0.0, 0.01};
    const Vector3 v0 = Vector3{0.02, 0.01, -0.03} - rfb::cross(frame.omega(), x0 - frame.origin());
    session.addParticle(1, x0, v0);
    session.commands({"fix integrate all nve/sphere", frameCommand(omega)});
    const double jacobi0 = frame.jacobiIntegral(x0, v0);
    double worst = 0.0;
    for (int block = 0; block < 10; ++block) {
        session.command("run 10000 pre no post no");
        const double j = frame.jacobiIntegral(session.position(1), session.velocity(1));
        worst = std::max(worst, std::fabs(j - jacobi0) / std::fabs(jacobi0));
    }
    EXPECT_LT(worst, 1e-10);  // measured 2.2e-12
    std::printf("[ measured ] complete frame: worst relative Jacobi deviation %.3g over 1e5 steps\n", worst);
}

TEST(FixRotatingFrame, gravity_in_frame_matches_lab_free_fall_and_reported_vector)
{
    LiggghtsSession session;
    session.paperSetup(1.0);
    const double omega = rfbtest::omegaForG(10.0);
    const Vector3 x0{0.04, 0.0, 0.0};
    const rfb::RotatingFrame frame({0, omega, 0}, {0.001, 0, -0.002});
    // At rest in the lab: moving at -w x r in the frame.
    session.addParticle(1, x0, -rfb::cross(frame.omega(), x0 - frame.origin()));
    session.commands({"fix integrate all nve/sphere", frameCommand(omega, "gravity 9.81 0 0 -1")});
    const int steps = 8000;
    session.command("run " + std::to_string(steps));
    const double t = steps * rfbtest::timeStep, angle = omega * t;
    const Vector3 expected = frame.labPointToFrame(x0 + Vector3{0, 0, -9.81} * (0.5 * t * t), angle);
    const double error = rfb::norm(session.position(1) - expected);
    EXPECT_LT(error, 1e-10 * rfbtest::vesselRadius);
    std::printf("[ measured ] gravity in the frame: %.3g R off the lab free fall\n", error / rfbtest::vesselRadius);
    const Vector3 g = frame.labToFrame({0, 0, -9.81}, angle);
    EXPECT_NEAR(session.fixVector("frame", 0), angle, 1e-9);
    EXPECT_NEAR(session.fixVector("frame", 1), g.x, 1e-9);
    EXPECT_NEAR(session.fixVector("frame", 3), g.z, 1e-9);
}

TEST(FixRotatingFrame, particle_at_rest_in_lab_traces_circle_in_frame)
{
    LiggghtsSession session;
    session.paperSetup(1.0);
    const double omega = rfbtest::omegaForG(10.0);
    const rfb::RotatingFrame frame({0, omega, 0}, {0.001, 0, -0.002});
    const Vector3 x0{0.045, 0.02, 0.0};
    session.addParticle(1, x0, -rfb::cross(frame.omega(), x0 - frame.origin()));
    session.commands({"fix integrate all nve/sphere", frameCommand(omega)});
    double worst = 0.0;
    for (int block = 1; block <= 5; ++block) {
        session.command("run 2000 pre no post no");
        const double t = block * 2000 * rfbtest::timeStep;
        worst = std::max(worst, rfb::norm(session.position(1) - frame.labPointToFrame(x0, omega * t)));
    }
    EXPECT_LT(worst, 1e-9 * rfbtest::vesselRadius);
}

TEST(FixRotatingFrame, omega_zero_frame_leaves_motion_untouched)
{
    LiggghtsSession session;
    session.paperSetup(1.0);
    session.addParticle(1, {0, 0, 0}, {1, 2, 3});
    session.commands({"fix integrate all nve/sphere", "fix frame all rotating/frame omega 0 0 0",
                      "run 1000"});
    const Vector3 x = session.position(1);
    EXPECT_NEAR(x.x, 1000 * rfbtest::timeStep * 1, 1e-15);
    EXPECT_NEAR(x.z, 1000 * rfbtest::timeStep * 3, 1e-15);
    EXPECT_EQ(session.fixScalar("frame"), 0.0);
}

TEST(FixRotatingFrame, styles_survive_clear)
{
    LiggghtsSession session;
    const std::string path = rfbtest::temporaryPath("clear.in");
    {
        std::ofstream in(path);
        in << "atom_style granular\nunits si\nregion b block -1 1 -1 1 -1 1\ncreate_box 1 b\n"
              "fix f all rotating/frame omega 0 1 0\nclear\n"
              "atom_style granular\nunits si\nregion b block -1 1 -1 1 -1 1\ncreate_box 1 b\n"
              "fix f all rotating/frame omega 0 2 0\n"
              "fix s all spray/coating cone apex 0 0 0 axis 0 0 1 height 0.04 halfangle 30 frame f\n";
    }
    session.runFile(path);
    std::remove(path.c_str());
    EXPECT_TRUE(rfb::stylesRegistered(session.lmp));
    EXPECT_NO_THROW(session.fixScalar("f"));
    EXPECT_NO_THROW(session.fixVector("s", 0));
}
