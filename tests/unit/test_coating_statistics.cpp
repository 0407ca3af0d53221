// Coating statistics (paper eq. 19) against values computed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "CoatingStatistics.h"
#include "ContactParameters.h"

TEST(CoatingMoments, population_statistics_of_a_small_sample)
{
    rfb::CoatingMoments m;
    for (double c : {0.0, 2.0, 4.0, 6.0}) m.add(c);
    EXPECT_DOUBLE_EQ(m.mean, 3.0);
    EXPECT_DOUBLE_EQ(m.variance(), 5.0);  // (9+1+1+9)/4: population, not sample
    EXPECT_DOUBLE_EQ(m.coefficientOfVariation(), std::sqrt(5.0) / 3.0);  // paper eq. 19
    EXPECT_DOUBLE_EQ(m.uncoatedFraction(), 0.25);
}

TEST(CoatingMoments, merging_partial_sums_equals_one_pass)
{
    rfb::CoatingMoments all, a, b, c;
    for (int i = 0; i < 1000; ++i) {
        const double value = std::fmod(i * 37.0, 101.0);
        all.add(value);
        (i < 300 ? a : (i < 710 ? b : c)).add(value);
    }
    a.merge(b);
    a.merge(c);
    EXPECT_EQ(a.count, all.count);
    EXPECT_NEAR(a.mean, all.mean, 1e-12 * all.mean);
    EXPECT_NEAR(a.m2, all.m2, 1e-10 * all.m2);
    EXPECT_EQ(a.uncoated, all.uncoated);
}

TEST(CirculationTally, first_entry_counts_but_has_no_interval)
{
    rfb::CirculationTally tally;
    tally.entry(-1.0, 0.5);
    tally.entry(0.7, 1.5);
    tally.entry(1.6, 2.0);
    EXPECT_EQ(tally.entries, 3.0);
    EXPECT_NEAR(tally.meanCirculationTime(), (0.8 + 0.4) / 2, 1e-15);
}

TEST(ContactParameters, paper_derived_numbers)
{
    const double m = rfb::sphereMass(2e-3, 1373.0);
    EXPECT_NEAR(m, 5.75e-6, 0.005e-6);                         // docs/design.md#derived-numbers
    EXPECT_NEAR(rfb::vibrationPeriod(m, 5000.0), 2.13e-4, 0.005e-4);  // paper eq. 17
    // paper eq. 18 at the 40 G wall speed, by hand: sqrt(pi 2e-3 1373 / 30000) 4.85 = 0.0822.
    // The paper says k = 5000 N/m keeps delta/d below 5 %; its own eq. 18 gives 8.2 %
    // (below Mikami's 10 % criterion, not below 5 %).
    EXPECT_NEAR(rfb::maximumOverlapRatio(2e-3, 1373.0, 5000.0, 4.85), 0.0822, 0.0001);
    // paper eq. 12: the damped oscillator of that damping rebounds with e.
    const double mEff = 0.5 * m, k = 5000.0, eta = rfb::dampingFromRestitution(0.9, mEff, k);
    const double w0 = std::sqrt(k / mEff), zeta = eta / (2 * std::sqrt(k * mEff));
    EXPECT_NEAR(std::exp(-zeta * w0 * M_PI / (w0 * std::sqrt(1 - zeta * zeta))), 0.9, 1e-12);
}
