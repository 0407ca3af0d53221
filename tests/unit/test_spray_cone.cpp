// Cone geometry and the shadow ray caster.
#include <gtest/gtest.h>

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
