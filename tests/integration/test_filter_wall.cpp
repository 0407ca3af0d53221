// The bag filter at rest in the lab, seen from the rotating frame (cases/common/filter_wall.in,
// included as the coupled cases include it): its surface moves at -omega x r. A particle pressed
// onto it from rest (a central force towards the axis, no frame forces: only the wall's motion is
// tested) slides until its contact point moves with the surface, then rolls. Rolling from rest on
// a moving surface, friction's impulse J gives m v = J and I w = a J (I = 2/5 m a^2), so at the
// end of the slip the centre moves at 2/7 of the surface's speed (the curvature a / (Rf + a) of
// the path changes that by a few per cent). The exact statement is the rolling condition itself:
// the contact point's velocity v + w x (-a n) equals the surface's, -omega x (Rf n). It holds for
// the primitive (default) to the overlap, and for the 240-gon mesh turned by move/mesh (the
// earlier model) to its facets' inscribed radius; a primitive whose surface speed were taken at
// the particle's centre (LIGGGHTS' shear keyword without the Rf / (Rf + a) factor) would be
// a / Rf = 5 % off, and one turning the wrong way would give the opposite sign.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <utility>
#include <stdexcept>
#include <string>

#include "Vector3.h"
#include "lammps.h"
#include "liggghts_session.h"
#include "modify.h"
#include "paper_contact.h"

#ifndef RFB_PYTHON
#error "RFB_PYTHON must name Debian's python3 (set in tests/integration/CMakeLists.txt)"
#endif

using rfb::Vector3;
using rfbtest::LiggghtsSession;
using rfbtest::number;

namespace {

constexpr double filterRadius = 0.02;  // the cases' default (Allrun --filter)
constexpr double omega = 40.0;         // rad/s about +y: 10 G at the vessel wall is 40.4

struct Rolling {
    double slipOverSurface;  // |contact point velocity - surface velocity| / (omega Rf)
    double centreOverSurface;  // tangential speed of the centre / (omega Rf), signed along -omega x n
    bool filterMoves;          // a move/mesh fix was defined
};

// The filter the cases define (cases/common/filter_wall.in with filterMesh 0 or 1).
void casesFilter(LiggghtsSession& session, int filterMesh)
{
    const std::string meshDir = rfbtest::temporaryPath("filter_meshes");
    if (filterMesh) {
        const std::string make = std::string(RFB_PYTHON) + " " + RFB_CASES_COMMON_DIR +
                                 "/../rfb-dem/make_meshes.py --dir " + meshDir + " --depth 0.006 --periodic --filter " +
                                 number(filterRadius) + " > /dev/null";
        if (std::system(make.c_str()) != 0) throw std::runtime_error("make_meshes.py failed: " + make);
    }
    session.commands({"variable labFrame equal 0", "variable filterAtRest equal 1",
                      "variable filterMesh equal " + std::to_string(filterMesh), "variable vesselMesh equal 0",
                      "variable filterRadius equal " + number(filterRadius), "variable omega equal " + number(omega),
                      "variable meshDir string " + meshDir});
    session.runFile(std::string(RFB_CASES_COMMON_DIR) + "/filter_wall.in");  // reads the mesh now
    if (filterMesh) std::system(("rm -rf " + meshDir).c_str());
}

// Place a particle touching the filter at rest, press it towards the axis with 20 times its
// weight, run `seconds`, and read the rolling condition in the particle's own radial basis.
template <typename Wall>
Rolling pressOntoFilter(Wall defineWall, bool readsMeshes, double seconds)
{
    LiggghtsSession session(readsMeshes);
    rfbtest::includePaperContactLaw(session, 0.05);
    const double a = 0.5 * rfbtest::variable(session, "d");
    defineWall(session);
    // at 30 degrees round the axis in the x-z plane, resting on the filter under the push
    const double push = 20 * rfbtest::variable(session, "mp") * 9.81;
    const double angle = M_PI / 6, rho = filterRadius + a - push / rfbtest::variable(session, "kn");
    rfbtest::addPaperParticle(session, 1, {rho * std::sin(angle), 0, rho * std::cos(angle)}, {0, 0, 0});
    session.commands({"variable pushX atom -" + number(push) + "*x/sqrt(x*x+z*z)",
                      "variable pushZ atom -" + number(push) + "*z/sqrt(x*x+z*z)",
                      "fix push all addforce v_pushX 0 v_pushZ", "fix integrate all nve/sphere",
                      "run " + std::to_string(static_cast<int>(std::lround(seconds / rfbtest::variable(session, "dt"))))});

    const Vector3 x = session.position(1), v = session.velocity(1), w = rfbtest::angularVelocity(session, 1);
    const double r = std::hypot(x.x, x.z);
    const Vector3 n{x.x / r, 0, x.z / r};
    const Vector3 axis{0, 1, 0};
    const Vector3 contact = v + cross(w, -a * n);
    const Vector3 surface = -omega * filterRadius * cross(axis, n);
    const Vector3 along = -1.0 * cross(axis, n);  // the surface's direction of motion
    const double speed = omega * filterRadius;
    bool moves = false;
    for (int i = 0; i < session.lmp->modify->nfix; ++i)
        moves = moves || std::string(session.lmp->modify->fix[i]->style) == "move/mesh";
    return {norm(contact - surface) / speed, dot(v, along) / speed, moves};
}

Rolling pressOntoCasesFilter(int filterMesh, double seconds)
{
    return pressOntoFilter([&](LiggghtsSession& s) { casesFilter(s, filterMesh); }, filterMesh == 1, seconds);
}

}  // namespace

// The default: the primitive cylinder of fix wall/gran/turning (omega -omega about +y).
TEST(FilterWall, primitive_at_lab_rest_rolls_a_pressed_particle_with_the_surface)
{
    // slip phase: mu 20 g over (1 + 5/2) of the surface speed 0.8 m/s, about 3 ms; then rolling
    const Rolling r = pressOntoCasesFilter(0, 0.012);
    RecordProperty("slip_over_surface_speed", number(r.slipOverSurface));
    RecordProperty("centre_over_surface_speed", number(r.centreOverSurface));
    EXPECT_LT(r.slipOverSurface, 0.005);
    EXPECT_NEAR(r.centreOverSurface, 2.0 / 7.0, 0.03);
    EXPECT_FALSE(r.filterMoves);  // nothing moves: no neighbour rebuilds forced by the wall
}

// The earlier model: the 240-gon mesh turned at -omega by move/mesh, the same surface motion.
TEST(FilterWall, mesh_turned_against_the_frame_rolls_the_particle_the_same_way)
{
    const Rolling primitive = pressOntoCasesFilter(0, 0.012), mesh = pressOntoCasesFilter(1, 0.012);
    RecordProperty("mesh_slip_over_surface_speed", number(mesh.slipOverSurface));
    RecordProperty("mesh_centre_over_surface_speed", number(mesh.centreOverSurface));
    EXPECT_TRUE(mesh.filterMoves);
    // the facet corners pass under the particle at 5/7 of 0.8 m/s, 0.52 mm apart, as bumps of
    // Rf (1 - cos(pi/240)) = 1.7 um: a radial velocity of about 2 pi 1100 Hz 1.7 um = 0.012 m/s,
    // 1.5 % of the surface speed, in the instantaneous contact velocity (measured 1.1 %)
    EXPECT_LT(mesh.slipOverSurface, 0.03);
    EXPECT_NEAR(mesh.centreOverSurface, primitive.centreOverSurface, 0.01);
}

// Why the cases do not use wall/gran's own `shear x W` on the ycylinder (which turns a cylinder
// when dim is not its axis): LIGGGHTS 3.8 swaps the radial vector's x and z there, so at 30
// degrees its surface velocity is not the turning surface's. Pinned so that a LIGGGHTS that
// fixes it shows here (then the stock keyword could replace fix wall/gran/turning).
TEST(FilterWall, stock_shear_on_a_ycylinder_does_not_turn_the_surface)
{
    const Rolling r = pressOntoFilter(
        [](LiggghtsSession& s) {
            s.command("fix filter all wall/gran model hooke/stiffness tangential history primitive type 2 "
                      "ycylinder " + number(filterRadius) + " 0 0 shear x " + number(-omega) + " absolute_damping on");
        },
        false, 0.012);
    RecordProperty("stock_slip_over_surface_speed", number(r.slipOverSurface));
    EXPECT_GT(r.slipOverSurface, 0.1);
}

namespace {

struct State {
    Vector3 x, v, w;
};

// An oblique, spinning impact on the outside of the filter and one on the inside of the vessel
// (ycylinder R = 0.06), 600 steps each, with the given wall fix (`WALL` replaced by the cylinder).
State impacts(const std::string& wallFix)
{
    LiggghtsSession session;
    rfbtest::includePaperContactLaw(session, 0.07);
    std::string filter = wallFix, vessel = wallFix;
    filter.replace(filter.find("WALL"), 4, "ycylinder " + number(filterRadius) + " 0 0");
    vessel.replace(vessel.find("WALL"), 4, "ycylinder 0.06 0 0");
    session.commands({"fix filter all " + filter, "fix vessel all " + vessel});
    rfbtest::addPaperParticle(session, 1, {0.003, 0.001, 0.0225}, {0.4, 0.05, -0.6}, {30, -20, 10});
    rfbtest::addPaperParticle(session, 2, {-0.004, -0.001, -0.0565}, {-0.3, 0.02, -0.5}, {-10, 40, 5});
    session.commands({"fix integrate all nve/sphere", "run 600"});
    State s;
    s.x = session.position(1) + session.position(2);
    s.v = session.velocity(1) + session.velocity(2);
    s.w = rfbtest::angularVelocity(session, 1) + rfbtest::angularVelocity(session, 2);
    return s;
}

}  // namespace

// At omega 0 the turning wall is wall/gran's primitive: the same contact law, history and
// neighbour list, so the same trajectories to the last bit.
TEST(FilterWall, at_omega_zero_the_turning_wall_is_wall_gran_to_the_bit)
{
    const std::string law = "model hooke/stiffness tangential history primitive type 2 WALL absolute_damping on";
    const State stock = impacts("wall/gran " + law), turning = impacts("wall/gran/turning " + law + " omega 0");
    for (const auto& [a, b] : {std::pair{stock.x, turning.x}, std::pair{stock.v, turning.v}, std::pair{stock.w, turning.w}}) {
        EXPECT_EQ(a.x, b.x);
        EXPECT_EQ(a.y, b.y);
        EXPECT_EQ(a.z, b.z);
    }
    // and the impacts did touch the walls: the particles left with other velocities
    EXPECT_GT(norm(stock.v - Vector3{0.1, 0.07, -1.1}), 0.1);
}
