// The numbers of the DEM stability guards (coupling/StabilityLimits.h) against the paper's
// Table 2 and the closed-form stability limit of velocity Verlet on a linear spring.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ContactParameters.h"
#include "StabilityLimits.h"

TEST(StabilityLimits, paper_time_step_is_about_a_fourteenth_of_the_vibration_period)
{
    // Table 2: d 2 mm, rho 1373 kg/m3, k_n 5000 N/m, dt 1.5e-5 s; eq. 17 gives T_d = 2.13096e-4 s
    const double mass = rfb::sphereMass(2e-3, 1373.0);
    EXPECT_NEAR(rfb::vibrationPeriod(mass, 5000.0), 2.13096e-4, 1e-9);
    EXPECT_NEAR(rfb::timeStepRatio(1.5e-5, mass, 5000.0), 0.070391, 1e-6);
    EXPECT_LT(rfb::timeStepRatio(1.5e-5, mass, 5000.0), rfb::kPaperTimeStepRatio);
}

TEST(StabilityLimits, verlet_limit_is_where_an_undamped_spring_stops_oscillating_boundedly)
{
    EXPECT_NEAR(rfb::verletStableTimeStepRatio(0.5), 0.2250791, 1e-7);
    EXPECT_NEAR(rfb::verletStableTimeStepRatio(1.0), 1.0 / M_PI, 1e-12);
    EXPECT_NEAR(rfb::chainStableTimeStepRatio(), 1.0 / (2.0 * M_PI), 1e-12);
    // the limit itself: velocity Verlet on x'' = -omega^2 x, amplification matrix trace 2 - (omega dt)^2;
    // bounded for |trace| <= 2, i.e. omega dt <= 2. Integrate just below and just above it.
    const double mass = 1.0, stiffness = 1.0, period = rfb::vibrationPeriod(mass, stiffness);
    for (double factor : {0.99, 1.01}) {
        const double dt = factor * rfb::verletStableTimeStepRatio(1.0) * period;
        double x = 1.0, v = 0.0, a = -stiffness * x / mass, largest = 0.0;
        for (int step = 0; step < 5000; ++step) {
            v += 0.5 * dt * a;
            x += dt * v;
            a = -stiffness * x / mass;
            v += 0.5 * dt * a;
            largest = std::max(largest, std::fabs(x));
        }
        if (factor < 1.0)
            EXPECT_LT(largest, 10.0) << "bounded below the limit";
        else
            EXPECT_GT(largest, 1e3) << "growing above the limit";
    }
}

TEST(StabilityLimits, chain_limit_is_where_a_chain_of_equal_particles_starts_to_grow)
{
    // N equal masses on a ring of springs: the fastest mode (neighbours in antiphase) has
    // omega = 2 sqrt(k/m); velocity Verlet keeps the chain bounded below chainStableTimeStepRatio.
    const int n = 16;
    const double mass = 1.0, stiffness = 1.0, period = rfb::vibrationPeriod(mass, stiffness);
    for (double factor : {0.99, 1.01}) {
        const double dt = factor * rfb::chainStableTimeStepRatio() * period;
        std::vector<double> x(n), v(n, 0.0), a(n);
        for (int i = 0; i < n; ++i) x[i] = (i % 2 ? 1e-3 : -1e-3) * (1.0 + 0.01 * i);  // mostly the fastest mode
        auto forces = [&]() {
            for (int i = 0; i < n; ++i)
                a[i] = stiffness * (x[(i + 1) % n] - 2 * x[i] + x[(i + n - 1) % n]) / mass;
        };
        forces();
        double largest = 0.0;
        for (int step = 0; step < 20000; ++step) {
            for (int i = 0; i < n; ++i) { v[i] += 0.5 * dt * a[i]; x[i] += dt * v[i]; }
            forces();
            for (int i = 0; i < n; ++i) { v[i] += 0.5 * dt * a[i]; largest = std::max(largest, std::fabs(x[i])); }
        }
        if (factor < 1.0)
            EXPECT_LT(largest, 1e-2) << "bounded below the chain limit";
        else
            EXPECT_GT(largest, 1.0) << "growing above the chain limit";
    }
}

TEST(StabilityLimits, overlap_ratio_is_a_fraction_of_the_smaller_diameter)
{
    EXPECT_NEAR(rfb::overlapRatio(1e-3, 1e-3, 1.9e-3), 0.05, 1e-12);
    EXPECT_NEAR(rfb::overlapRatio(1e-3, 2e-3, 2.8e-3), 0.1, 1e-12);  // 0.2 mm of a 2 mm sphere
    EXPECT_LE(rfb::overlapRatio(1e-3, 1e-3, 2.1e-3), 0.0);           // apart
}
