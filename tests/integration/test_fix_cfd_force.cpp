// fix cfd/force: the held force against the exact motion it must give, and its per-particle
// array readable by a dump at any time (before a run, after a restart, after the atoms grew).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "atom.h"
#include "fix_cfd_force.h"
#include "lammps.h"
#include "liggghts_session.h"
#include "modify.h"

using rfb::Vector3;
using rfbtest::LiggghtsSession;

namespace {

LAMMPS_NS::FixCfdForce* cfdForce(LiggghtsSession& session, const std::string& id)
{
    const int index = session.lmp->modify->find_fix(id.c_str());
    if (index < 0) return nullptr;
    return static_cast<LAMMPS_NS::FixCfdForce*>(session.lmp->modify->fix[index]);
}

// Angular momentum about the y axis through the origin, per unit mass: z vx - x vz.
double angularMomentum(LiggghtsSession& session)
{
    const Vector3 x = session.position(1), v = session.velocity(1);
    return x.z * v.x - x.x * v.z;
}

// One particle circling the y axis at radius R and speed v with no gravity and no contact; every
// `steps` DEM steps the "solver" sets the centripetal force m v^2 / R towards the axis at the
// particle's place, as cfdDemFoam does at each coupling step. Returns the relative change of
// the angular momentum over `intervals` coupling intervals.
double circlingMomentumChange(const std::string& fixLine, int steps, int intervals)
{
    LiggghtsSession session;
    session.paperSetup(0.1);
    const double R = 0.05, speed = 2.0;  // omega R at 10 G is 2.0 m/s: the bed's own speed
    session.addParticle(1, {R, 0, 0}, {0, 0, speed});
    // run 0 first: LIGGGHTS' fix property/atom sets every particle's values to their defaults
    // at the set-up of the first run, so forces written before it are lost (cfdDemFoam runs the
    // DEM first and sets the forces after it)
    session.commands({"fix integrate all nve/sphere", fixLine, "run 0"});
    LAMMPS_NS::FixCfdForce* fix = cfdForce(session, "gas");
    const double mass = session.lmp->atom->rmass[0];
    const double L0 = angularMomentum(session);
    for (int k = 0; k < intervals; ++k) {
        const Vector3 x = session.position(1);
        const double r = std::hypot(x.x, x.z), pull = mass * speed * speed / R;
        double** force = fix->forces();
        force[0][0] = -pull * x.x / r;
        force[0][1] = 0.0;
        force[0][2] = -pull * x.z / r;
        fix->forcesSet();
        // the first with a set-up, so that the first half-step already has the force
        session.command("run " + std::to_string(steps) + (k == 0 ? "" : " pre no post no"));
    }
    return (angularMomentum(session) - L0) / L0;
}

std::vector<std::vector<double>> readDump(const std::string& path)
{
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {}
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
        std::istringstream s(line);
        std::vector<double> row;
        for (double value; s >> value;) row.push_back(value);
        rows.push_back(row);
    }
    return rows;
}

const char* sprayLine = "fix spray all spray/coating cone apex 0 0 0 axis 0 0 1 height 0.048 halfangle 30";

}  // namespace

// Velocity Verlet with a force along the radius at the particle's current place conserves the
// angular momentum about the axis exactly (x(n+1) x v(n+1/2) = x(n) x v(n+1/2)): the axial hold
// must leave it to round-off. Held in Cartesian components the force keeps pointing at where the
// particle was, a forward push of about F sin(angle travelled): over 10 steps of 1.5e-5 s at 2 m/s,
// 0.006 rad, so about 2 % of the momentum per revolution; the test asks for a change of that sign
// and size, so that it fails if the hold stops turning with the particle.
TEST(FixCfdForce, axial_hold_exerts_no_torque_on_a_circling_particle)
{
    const int steps = 10, intervals = 1000;  // 0.15 s: one revolution of 0.157 s
    const double axial = circlingMomentumChange("fix gas all cfd/force axis 0 1 0", steps, intervals);
    const double cartesian = circlingMomentumChange("fix gas all cfd/force", steps, intervals);
    EXPECT_LT(std::fabs(axial), 1e-12) << "axial hold: relative change of the angular momentum";
    // the forward push: mean angle travelled in an interval d/2 with d = v steps dt / R, so
    // dL/L = (d/2) (pull / m) t / v = (d/2) v t / R
    const double d = 2.0 * steps * rfbtest::timeStep / 0.05, expected = 0.5 * d * 2.0 * 0.15 / 0.05;
    EXPECT_GT(cartesian, 0.5 * expected) << "Cartesian hold: the push forward is missing";
    EXPECT_LT(cartesian, 1.5 * expected);
}

TEST(FixCfdForce, the_particle_keeps_its_radius_under_the_axial_hold)
{
    // the centripetal force set once and held in the particle's basis keeps the circle (to the
    // integrator's O(dt^2) error); held in Cartesian components it would pull along -x all the
    // way round and the particle would leave the circle within a quarter turn
    LiggghtsSession session;
    session.paperSetup(0.1);
    session.addParticle(1, {0.05, 0, 0}, {0, 0, 2.0});
    session.commands({"fix integrate all nve/sphere", "fix gas all cfd/force axis 0 1 0", "run 0"});
    LAMMPS_NS::FixCfdForce* fix = cfdForce(session, "gas");
    const double pull = session.lmp->atom->rmass[0] * 2.0 * 2.0 / 0.05;
    // set once, at the start: held in the particle's basis it stays centripetal all the way round
    double** force = fix->forces();
    force[0][0] = -pull;
    force[0][1] = force[0][2] = 0.0;
    fix->forcesSet();
    session.command("run 10472");  // one revolution (2 pi R / v / dt); the set-up adds the force
    const Vector3 x = session.position(1);
    EXPECT_NEAR(std::hypot(x.x, x.z), 0.05, 1e-6);
    EXPECT_NEAR(x.y, 0.0, 1e-15);
}

// A dump reads a fix's array_atom directly. The fixes' arrays live in fix property/atom stores
// that move when the atoms grow: they must be valid before the first run (a coupled run
// continued from a checkpoint at its end time runs no step and writes its final dump; this
// crashed in DumpCustom::pack_fix) and after the atoms outgrew the first allocation.
TEST(FixCfdForce, per_particle_arrays_are_dumpable_before_a_run_and_after_the_atoms_grow)
{
    LiggghtsSession session;
    session.paperSetup(0.03);
    session.addParticle(1, {0.001, 0.002, 0.003}, {0, 0, 0});
    session.commands({"fix integrate all nve/sphere", "fix gas all cfd/force axis 0 1 0", sprayLine});
    cfdForce(session, "gas")->forces()[0][2] = 1.5e-4;
    const std::string first = rfbtest::temporaryPath("before_run.dump");
    session.command("write_dump all custom " + first + " id f_gas[3] f_spray[1] f_spray[4]");
    const auto rows = readDump(first);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0], (std::vector<double>{1, 1.5e-4, 0.0, -1.0}));  // last exit -1: never in the zone

    const int before = session.lmp->atom->nmax;
    session.commands({"lattice sc 0.0012", "region fill block -0.02 0.02 -0.02 0.02 -0.02 0.02 units box",
                      "create_atoms 1 region fill"});
    ASSERT_GT(session.lmp->atom->nmax, before) << "the test must make the atoms outgrow their arrays";
    const std::string second = rfbtest::temporaryPath("after_growth.dump");
    session.command("write_dump all custom " + second + " id f_gas[3] f_spray[4]");
    const auto grown = readDump(second);
    ASSERT_EQ(static_cast<int>(grown.size()), session.count());
    for (const auto& row : grown) {
        ASSERT_EQ(row.size(), 3u);
        EXPECT_EQ(row[1], row[0] == 1 ? 1.5e-4 : 0.0) << "particle " << row[0];
        EXPECT_EQ(row[2], -1.0) << "particle " << row[0];
    }
}
