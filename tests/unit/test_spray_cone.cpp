// Cone geometry and the shadow ray caster.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "RotatingFrame.h"
#include "SprayCone.h"
#include "SprayShadow.h"

using rfb::SprayCone;
using rfb::SprayShadow;
using rfb::Vector3;

namespace {
const double deg = M_PI / 180.0;
}

TEST(SprayCone, contains_points_inside_and_rejects_points_outside)
{
    const SprayCone cone({0, 0, 0}, {0, 0, 2}, 0.048, 30 * deg);
    EXPECT_TRUE(cone.contains({0, 0, 0.02}));
    EXPECT_TRUE(cone.contains({0.02 * std::tan(30 * deg) * 0.999, 0, 0.02}));
    EXPECT_FALSE(cone.contains({0.02 * std::tan(30 * deg) * 1.001, 0, 0.02}));
    EXPECT_FALSE(cone.contains({0, 0, 0.049}));   // beyond the height
    EXPECT_FALSE(cone.contains({0, 0, -0.001}));  // behind the apex
}

TEST(SprayCone, rejects_degenerate_geometry)
{
    EXPECT_THROW(SprayCone({0, 0, 0}, {0, 0, 0}, 1, 0.5), std::invalid_argument);
    EXPECT_THROW(SprayCone({0, 0, 0}, {0, 0, 1}, -1, 0.5), std::invalid_argument);
    EXPECT_THROW(SprayCone({0, 0, 0}, {0, 0, 1}, 1, M_PI / 2), std::invalid_argument);
}

TEST(SprayCone, turns_backwards_in_the_rotating_frame)
{
    const rfb::RotatingFrame frame({0, 1.0, 0}, {0, 0, 0});
    const SprayCone cone({0, 0, 0}, {0, 0, 1}, 0.05, 30 * deg);
    const SprayCone seen = cone.inFrame(frame, 0.5 * M_PI);
    // Rotating the lab z axis by -pi/2 about y gives -x.
    EXPECT_NEAR(seen.axis().x, -1.0, 1e-15);
    EXPECT_NEAR(seen.axis().z, 0.0, 1e-15);
}

TEST(SprayCone, within_distance_holds_for_every_point_near_the_cone)
{
    // Points of the cone (uniform in a, on rays of every angle, at every depth) pushed by up to
    // the margin in random directions: the test must never say no. A wrong sign or a missing
    // term in the inflated cone lets particles enter the zone unseen by fix spray/coating.
    const SprayCone cone({0.01, -0.02, 0.003}, {0.3, 1.0, -0.2}, 0.048, 30 * deg);
    Vector3 e1, e2;
    cone.basis(e1, e2);
    unsigned seed = 987u;
    auto uniform = [&seed]() { seed = seed * 1103515245u + 12345u; return (seed >> 8) / 16777216.0; };
    const double margin = 0.0015;
    int misses = 0;
    for (int i = 0; i < 20000; ++i) {
        const double a = cone.height() * uniform(), phi = 2 * M_PI * uniform();
        const double rho = a * cone.tanHalfAngle() * std::sqrt(uniform());
        const Vector3 inside = cone.apex() + cone.axis() * a + (e1 * std::cos(phi) + e2 * std::sin(phi)) * rho;
        Vector3 dir{uniform() - 0.5, uniform() - 0.5, uniform() - 0.5};
        dir = dir / rfb::norm(dir);
        const Vector3 p = inside + dir * (margin * uniform());
        if (!cone.withinDistance(p, margin)) ++misses;
        if (!cone.withinDistance(inside, 0.0)) ++misses;
    }
    EXPECT_EQ(misses, 0);
}

TEST(SprayCone, within_distance_rejects_points_beyond_the_margin)
{
    // Away from the apex and the rim the inflated cone is exact: a point pushed out along the
    // lateral surface's normal by 1.01 margins, or along the axis past the base, is outside.
    const SprayCone cone({0, 0, 0}, {0, 0, 1}, 0.048, 30 * deg);
    const double margin = 0.001, a = 0.02, t = 30 * deg;
    const Vector3 onSurface{a * std::tan(t), 0, a};
    const Vector3 normal{std::cos(t), 0, -std::sin(t)};
    EXPECT_TRUE(cone.withinDistance(onSurface + normal * (0.99 * margin), margin));
    EXPECT_FALSE(cone.withinDistance(onSurface + normal * (1.01 * margin), margin));
    EXPECT_TRUE(cone.withinDistance({0, 0, 0.048 + 0.99 * margin}, margin));
    EXPECT_FALSE(cone.withinDistance({0, 0, 0.048 + 1.01 * margin}, margin));
    EXPECT_FALSE(cone.withinDistance({0, 0, -1.01 * margin}, margin));
    EXPECT_FALSE(cone.contains(onSurface + normal * (0.99 * margin)));
}

TEST(SprayCone, reach_from_axis_bounds_how_far_a_turn_moves_the_cone)
{
    // The paper's cone, the frame axis y through the origin: the farthest points are on the
    // base rim, sqrt(h^2 + (h tan 30)^2) from the axis; the bound is that within 0.1 %.
    const SprayCone cone({0, 0, 0}, {0, 0, 1}, 0.048, 30 * deg);
    const double reach = cone.reachFromAxis({0, 0, 0}, {0, 1, 0});
    const double rim = std::hypot(0.048, 0.048 * std::tan(30 * deg));
    EXPECT_GE(reach, rim);
    EXPECT_LT(reach, rim * (1 + 1e-3));
    // A tilted cone off the axis: no sampled point of its surface farther than the reach, and
    // turning them by 0.01 rad moves none by more than 0.01 reach.
    const SprayCone tilted({0.01, -0.02, 0.003}, {0.3, 1.0, -0.2}, 0.05, 25 * deg);
    const rfb::RotatingFrame frame({0, 1.0, 0}, {0.002, 0, -0.001});
    const double r2 = tilted.reachFromAxis(frame.origin(), frame.axis());
    Vector3 e1, e2;
    tilted.basis(e1, e2);
    double farthest = 0.0, moved = 0.0;
    for (int i = 0; i <= 720; ++i) {
        const double phi = 2 * M_PI * i / 720;
        for (double a : {0.0, 0.5, 1.0}) {
            const Vector3 p = tilted.apex() + tilted.axis() * (a * tilted.height()) +
                              (e1 * std::cos(phi) + e2 * std::sin(phi)) * (a * tilted.height() * tilted.tanHalfAngle());
            const Vector3 d = p - frame.origin();
            const Vector3 off = d - frame.axis() * rfb::dot(d, frame.axis());
            farthest = std::max(farthest, rfb::norm(off));
            moved = std::max(moved, rfb::norm(frame.labPointToFrame(p, 0.01) - p));
        }
    }
    EXPECT_LE(farthest, r2 * (1 + 1e-12));
    EXPECT_GT(farthest, 0.999 * r2);  // and the bound is tight
    EXPECT_LE(moved, 0.01 * r2);
}

TEST(SprayShadow, ray_count_is_close_to_requested_and_rays_fill_the_cone)
{
    const SprayCone cone({0, 0, 0}, {0, 0, 1}, 0.05, 30 * deg);
    const SprayShadow shadow(cone, 1000);
    EXPECT_NEAR(shadow.rayCount(), 1000, 60);
    for (int i = 0; i < shadow.rayCount(); ++i)
        EXPECT_LE(std::acos(shadow.ray(i).z), 30 * deg + 1e-12);
}

TEST(SprayShadow, hidden_particle_behind_another_receives_no_ray)
{
    const SprayCone cone({0, 0, 0}, {0, 0, 1}, 0.05, 30 * deg);
    const SprayShadow shadow(cone, 4000);
    const std::vector<Vector3> centres{{0, 0, 0.03}, {0, 0, 0.01}};  // far one first
    const std::vector<double> radii{0.001, 0.001};
    const auto hits = shadow.firstHits(cone, centres, radii);
    int hitsFar = 0, hitsNear = 0;
    for (const auto& h : hits) {
        if (h.particle == 0) ++hitsFar;
        if (h.particle == 1) ++hitsNear;
    }
    EXPECT_EQ(hitsFar, 0);
    EXPECT_GT(hitsNear, 0);
}

TEST(SprayShadow, pruned_search_agrees_with_brute_force)
{
    const SprayCone cone({0.01, -0.02, 0.003}, {0.3, 1.0, -0.2}, 0.05, 25 * deg);
    const SprayShadow shadow(cone, 3000);
    std::vector<Vector3> centres;
    std::vector<double> radii;
    Vector3 e1, e2;
    cone.basis(e1, e2);
    unsigned seed = 12345;
    auto uniform = [&seed]() { seed = seed * 1103515245u + 12345u; return (seed >> 8) / 16777216.0; };
    for (int i = 0; i < 300; ++i) {
        const double along = 0.005 + 0.04 * uniform();
        const double a = (2 * uniform() - 1) * along * 0.5, b = (2 * uniform() - 1) * along * 0.5;
        centres.push_back(cone.apex() + cone.axis() * along + e1 * a + e2 * b);
        radii.push_back(0.0005 + 0.001 * uniform());
    }
    const auto hits = shadow.firstHits(cone, centres, radii);
    for (int ray = 0; ray < shadow.rayCount(); ++ray) {
        const Vector3 u = shadow.ray(ray);
        double best = INFINITY;
        int bestParticle = -1;
        for (size_t p = 0; p < centres.size(); ++p) {
            const Vector3 c = centres[p] - cone.apex();
            const double uc = rfb::dot(u, c), disc = uc * uc - rfb::dot(c, c) + radii[p] * radii[p];
            if (disc < 0) continue;
            const double t = std::max(0.0, uc - std::sqrt(disc));
            if (t < best) { best = t; bestParticle = static_cast<int>(p); }
        }
        ASSERT_EQ(hits[ray].particle, bestParticle) << "ray " << ray;
    }
}
