// fix rotating/frame inside LIGGGHTS against closed forms written here: a lab motion seen from
// a frame turning at omega about the axis through `origin` is the lab motion turned by
// -|omega| t (Rodrigues' formula below), not the kernel (coupling/RotatingFrame) the fix uses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "liggghts_session.h"
#include "neighbor_rfb.h"
#include "paper_contact.h"
#include "style_registry.h"

using rfb::Vector3;
using rfbtest::LiggghtsSession;

namespace {

const Vector3 axisOrigin{0.001, 0, -0.002};

std::string frameCommand(double omega, const std::string& extra = "")
{
    std::ostringstream s;
    s.precision(17);
    s << "fix frame all rotating/frame omega 0 " << omega << " 0 origin " << axisOrigin.x << " "
      << axisOrigin.y << " " << axisOrigin.z << " " << extra;
    return s.str();
}

// Rodrigues: v turned by `angle` about the unit vector k.
Vector3 turned(const Vector3& v, const Vector3& k, double angle)
{
    return v * std::cos(angle) + rfb::cross(k, v) * std::sin(angle) + k * (rfb::dot(k, v) * (1 - std::cos(angle)));
}

// The frame turns at +omega about y: a lab vector seen from it after time t is turned by -omega t,
// a lab point likewise about the axis through axisOrigin; a frame velocity is the turned lab
// velocity minus omega x r.
const Vector3 yAxis{0, 1, 0};
Vector3 labVectorInFrame(const Vector3& v, double omega, double t) { return turned(v, yAxis, -omega * t); }
Vector3 labPointInFrame(const Vector3& p, double omega, double t)
{
    return axisOrigin + turned(p - axisOrigin, yAxis, -omega * t);
}
Vector3 frameVelocity(const Vector3& labVelocity, const Vector3& framePoint, double omega, double t)
{
    return labVectorInFrame(labVelocity, omega, t) - rfb::cross(yAxis * omega, framePoint - axisOrigin);
}
// Jacobi integral per unit mass, 0.5 |v|^2 - 0.5 |omega x r|^2, conserved by a free particle in
// the frame (centrifugal potential, Coriolis does no work).
double jacobi(const Vector3& x, const Vector3& v, double omega)
{
    const Vector3 spin = rfb::cross(yAxis * omega, x - axisOrigin);
    return 0.5 * rfb::dot(v, v) - 0.5 * rfb::dot(spin, spin);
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
    const Vector3 u = v0 + rfb::cross(yAxis * omega, x0 - axisOrigin);  // lab velocity
    const double t = steps * rfbtest::timeStep;
    const Vector3 expected = labPointInFrame(x0 + u * t, omega, t);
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
    // Slow in the lab (0.04 m/s), so that it stays in the box for 1.5 s.
    const Vector3 x0{0.02, 0.0, 0.01};
    const Vector3 v0 = frameVelocity({0.02, 0.01, -0.03}, x0, omega, 0.0);
    session.addParticle(1, x0, v0);
    session.commands({"fix integrate all nve/sphere", frameCommand(omega)});
    const double jacobi0 = jacobi(x0, v0, omega);
    double worst = 0.0;
    for (int block = 0; block < 10; ++block) {
        session.command("run 10000 pre no post no");
        const double j = jacobi(session.position(1), session.velocity(1), omega);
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
    const Vector3 x0{0.04, 0.0, 0.0}, gLab{0, 0, -9.81};
    // At rest in the lab: moving at -w x r in the frame.
    session.addParticle(1, x0, frameVelocity({}, x0, omega, 0.0));
    session.commands({"fix integrate all nve/sphere", frameCommand(omega, "gravity 9.81 0 0 -1")});
    const int steps = 8000;
    session.command("run " + std::to_string(steps));
    const double t = steps * rfbtest::timeStep, angle = omega * t;
    const Vector3 expected = labPointInFrame(x0 + gLab * (0.5 * t * t), omega, t);
    const double error = rfb::norm(session.position(1) - expected);
    EXPECT_LT(error, 1e-10 * rfbtest::vesselRadius);
    std::printf("[ measured ] gravity in the frame: %.3g R off the lab free fall\n", error / rfbtest::vesselRadius);
    // Lab gravity -z turned by -angle about y: (9.81 sin(angle), 0, -9.81 cos(angle)).
    EXPECT_NEAR(session.fixVector("frame", 0), angle, 1e-9);
    EXPECT_NEAR(session.fixVector("frame", 1), 9.81 * std::sin(angle), 1e-9);
    EXPECT_NEAR(session.fixVector("frame", 2), 0.0, 1e-12);
    EXPECT_NEAR(session.fixVector("frame", 3), -9.81 * std::cos(angle), 1e-9);
}

TEST(FixRotatingFrame, particle_at_rest_in_lab_traces_circle_in_frame)
{
    LiggghtsSession session;
    session.paperSetup(1.0);
    const double omega = rfbtest::omegaForG(10.0);
    const Vector3 x0{0.045, 0.02, 0.0};
    session.addParticle(1, x0, frameVelocity({}, x0, omega, 0.0));
    session.commands({"fix integrate all nve/sphere", frameCommand(omega)});
    double worst = 0.0;
    for (int block = 1; block <= 5; ++block) {
        session.command("run 2000 pre no post no");
        const double t = block * 2000 * rfbtest::timeStep;
        worst = std::max(worst, rfb::norm(session.position(1) - labPointInFrame(x0, omega, t)));
    }
    EXPECT_LT(worst, 1e-9 * rfbtest::vesselRadius);
}

TEST(FixRotatingFrame, spin_without_torque_is_lab_spin_turned_by_minus_omega_t_minus_omega)
{
    // Doc (fix_rotating_frame.txt, Spins): the stored angular velocity is relative to the frame;
    // without torque the lab spin is constant, so in frame components it is
    // turned(w_lab, -omega t) - omega. The particle flies free (no contact, no gravity).
    LiggghtsSession session;
    session.paperSetup(1.0);
    const double omega = rfbtest::omegaForG(40.0);
    const Vector3 x0{0.03, 0.0, 0.01}, labSpin{120.0, -35.0, 60.0};
    session.addParticle(1, x0, frameVelocity({0.1, 0.0, -0.05}, x0, omega, 0.0));
    rfbtest::setAngularVelocity(session, 1, labSpin - yAxis * omega);
    session.commands({"fix integrate all nve/sphere", frameCommand(omega)});
    const int steps = 3000;  // 0.045 s, 3.6 rad of frame turn
    session.command("run " + std::to_string(steps));
    const double t = steps * rfbtest::timeStep;
    const Vector3 expected = labVectorInFrame(labSpin, omega, t) - yAxis * omega;
    const double error = rfb::norm(rfbtest::angularVelocity(session, 1) - expected);
    // measured 1.1e-13 of |w_lab|: round-off of 3000 step rotations
    EXPECT_LT(error, 1e-11 * rfb::norm(labSpin)) << "spin off by " << error << " rad/s";
    std::printf("[ measured ] spin after %.2f rad of frame turn: %.3g of |w_lab| off the turned lab spin\n",
                omega * t, error / rfb::norm(labSpin));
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
    // and the Neighbor with the faster granular build is back in place of clear's new one
    EXPECT_NE(dynamic_cast<LAMMPS_NS::NeighborRfb*>(session.lmp->neighbor), nullptr);
}

namespace {

// An oblique collision of two spinning particles with the cases' contact law (friction on),
// 0.04 m off the axis at 40 G, over T = 3e-4 s (20 paper steps; the contact lasts ~5), once in
// the lab (no fix) and once in the frame; the frame state against the lab state mapped by the
// formulas above.
struct Pair {
    Vector3 x[2], v[2], w[2];
};

constexpr double relativeSpeed = 0.5830951894845301;  // |0.5 n + 0.3 across|, m/s

Pair collide(bool inFrame, int steps, double duration, double omega, const Vector3& normal)
{
    LiggghtsSession session;
    rfbtest::includePaperContactLaw(session, 0.1);
    const double a = 0.5 * rfbtest::variable(session, "d");
    session.command("timestep " + rfbtest::number(duration / steps));
    // Lab motion: the particles touch at t0 at c, normal n, relative speed 0.5 m/s along -n plus
    // 0.3 m/s across it; common drift u; spins of ~50 rad/s. t0 is on no step boundary: there
    // the first touch would be decided by round-off, differently in the two runs.
    const Vector3 c{0.04, 0.005, 0.01}, n = normal / rfb::norm(normal);
    const Vector3 across = rfb::cross(n, yAxis) / rfb::norm(rfb::cross(n, yAxis)), u{0.1, -0.05, 0.2};
    const double t0 = 3.3e-5;
    const Vector3 v[2] = {u + n * 0.25 + across * 0.15, u - n * 0.25 - across * 0.15};
    const Vector3 w[2] = {{50, -20, 30}, {-10, 40, 5}};
    const Vector3 x[2] = {c - n * a - v[0] * t0, c + n * a - v[1] * t0};
    for (int i = 0; i < 2; ++i) {
        // The frame coincides with the lab at t = 0.
        const Vector3 vi = inFrame ? frameVelocity(v[i], x[i], omega, 0.0) : v[i];
        rfbtest::addPaperParticle(session, i + 1, x[i], vi, inFrame ? w[i] - yAxis * omega : w[i]);
    }
    session.command("fix integrate all nve/sphere");
    if (inFrame) session.command(frameCommand(omega));
    session.command("run " + std::to_string(steps));
    Pair out;
    for (int i = 0; i < 2; ++i) {
        out.x[i] = session.position(i + 1);
        out.v[i] = session.velocity(i + 1);
        out.w[i] = rfbtest::angularVelocity(session, i + 1);
    }
    return out;
}

struct Difference {
    double position, velocity, spin;  // max over both particles, relative to d, |V_rel|, |w_lab|
};

Difference frameAgainstLab(const Pair& frame, const Pair& lab, double omega, double t)
{
    Difference d{0, 0, 0};
    for (int i = 0; i < 2; ++i) {
        const Vector3 x = labPointInFrame(lab.x[i], omega, t);
        d.position = std::max(d.position, rfb::norm(frame.x[i] - x) / 2e-3);
        d.velocity = std::max(d.velocity, rfb::norm(frame.v[i] - frameVelocity(lab.v[i], x, omega, t)) / relativeSpeed);
        const Vector3 w = labVectorInFrame(lab.w[i], omega, t) - yAxis * omega;
        d.spin = std::max(d.spin, rfb::norm(frame.w[i] - w) / rfb::norm(lab.w[i]));
    }
    return d;
}

double order(double coarse, double fine) { return std::log2(coarse / fine); }

}  // namespace

TEST(FixRotatingFrame, oblique_collision_in_frame_matches_the_same_collision_in_the_lab_at_every_dt)
{
    // Convergence study, frame against lab at T/20 (the paper's step) to T/160. Kick - exact
    // drift - kick in the complete frame is the lab's velocity Verlet seen from the turning frame
    // (the exact drift is the lab straight line turned by -omega dt), and the normal force and
    // the slip velocity are frame-independent (LIGGGHTS uses the contact radius a - delta/2). What
    // is left is LIGGGHTS' tangential spring, kept in the simulation's axes: it is not turned with
    // the frame about the contact normal, a difference ~ (omega . n) t_c that no dt removes; and
    // its cut to the tangent plane each step shrinks it by O((rate dt)^2), an O(dt) difference.
    const double omega = rfbtest::omegaForG(40.0), duration = 3e-4;
    auto csv = rfbtest::benchmarkCsv("frame_convergence.csv",
                                     "dt,velocity_normal_perp_axis,spin_normal_perp_axis,velocity_normal_tilted,"
                                     "spin_normal_tilted,velocity_against_fine_lab");
    const Vector3 perpendicular{1, 0, 0.3}, tilted{1, 0.4, 0.3};  // n . y = 0 and 0.34
    const Pair fineLab = collide(false, 1280, duration, omega, tilted);
    const int stepCounts[] = {20, 40, 80, 160};
    std::vector<Difference> perp, tilt;
    std::vector<double> integrator;
    for (int steps : stepCounts) {
        const Pair framePerp = collide(true, steps, duration, omega, perpendicular);
        const Pair frameTilt = collide(true, steps, duration, omega, tilted);
        perp.push_back(frameAgainstLab(framePerp, collide(false, steps, duration, omega, perpendicular), omega, duration));
        tilt.push_back(frameAgainstLab(frameTilt, collide(false, steps, duration, omega, tilted), omega, duration));
        integrator.push_back(frameAgainstLab(frameTilt, fineLab, omega, duration).velocity);
        const double dt = duration / steps;
        std::printf("[ measured ] dt %.3g s, frame - lab: n perpendicular to omega: velocity %.3g, spin %.3g, "
                    "position %.3g d; n tilted: velocity %.3g, spin %.3g; frame - lab at T/1280: velocity %.3g\n",
                    dt, perp.back().velocity, perp.back().spin, perp.back().position, tilt.back().velocity,
                    tilt.back().spin, integrator.back());
        if (csv)
            *csv << dt << "," << perp.back().velocity << "," << perp.back().spin << "," << tilt.back().velocity << ","
                 << tilt.back().spin << "," << integrator.back() << "\n";
    }
    for (size_t i = 0; i + 1 < perp.size(); ++i) {
        const double p = order(perp[i].velocity, perp[i + 1].velocity);
        const double q = order(tilt[i].velocity, tilt[i + 1].velocity);
        std::printf("[ measured ] observed order dt %d -> %d: n perpendicular %.2f, n tilted %.2f\n",
                    stepCounts[i], stepCounts[i + 1], p, q);
        // measured: 1.02, 0.91, 0.83 (the O(dt) shrink of the spring); tilted: 0.09, 0.03, -0.02
        EXPECT_GT(p, 0.6) << "n perpendicular: frame - lab no longer falls like dt";
        EXPECT_LT(std::fabs(q), 0.3) << "n tilted: frame - lab should not depend on dt";
    }
    // measured at the paper's step: 1.5e-7 (velocity), 1.3e-6 (spin) with n perpendicular to
    // omega; 6.3e-5 and 5.7e-4 with n . y = 0.34 at 40 G. A frame force added explicitly
    // (first order) left 1.4e-2 R on a free particle (fix doc): it would show here as ~1e-2.
    EXPECT_LT(perp[0].velocity, 5e-7);
    EXPECT_LT(perp[0].spin, 5e-6);
    EXPECT_LT(tilt[0].velocity, 2e-4);
    EXPECT_LT(tilt[0].spin, 2e-3);
    // The integrator's own error (the same in both frames): against the lab at T/1280,
    // measured 1.1e-2 at the paper's step, 1.5e-3 at dt/2, then ~5e-4 (the first touch falls at
    // another phase of each step size: not a clean order).
    EXPECT_LT(integrator[0], 0.02);
}
