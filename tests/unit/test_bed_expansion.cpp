// Homogeneous expansion of the annular RFB bed (coupling/BedExpansion.h): against a drag law
// with a closed-form answer, the packed limits, and the paper's bed.
#include <gtest/gtest.h>

#include <cmath>

#include "BedExpansion.h"
#include "DragLaws.h"
#include "MinimumFluidization.h"

namespace {

// The paper's particles and air, R = 0.06 m, 10 G at the wall, packed bed r_i = 0.048, eps 0.4.
rfb::AnnularBed paperBed()
{
    return rfb::AnnularBed{0.06, 0.048, 0.4, std::sqrt(10 * 9.81 / 0.06), 2e-3, 1373.0, 1.205, 1.8e-5};
}

// A law with a closed form: K = K0 / eps, so the force at rest K U/eps = K0 U / eps^2 with
// U = u0 R / r balances w omega^2 r (w = (rho_p - rho_f) V_p) at eps(r) = c / r,
// c = sqrt(K0 u0 R / (w omega^2)). Solids (1 - c/r) r dr integrate to
// (R^2 - r^2)/2 - c (R - r), equal to the packed (1 - eps_p)(R^2 - r_i^2)/2 at
// r = c + sqrt((R - c)^2 - 2 S0); the elutriation radius (eps = 1) is c.
struct ClosedForm {
    rfb::AnnularBed bed;
    double u0, c;
    rfb::DragCoefficient law() const
    {
        const double w = (bed.particleDensity - bed.fluidDensity) * rfb::particleVolume(bed.diameter);
        const double k0 = c * c * w * bed.omega * bed.omega / (u0 * bed.outerRadius);
        return [k0](const rfb::DragInput& in) { return k0 / in.voidage; };
    }
};

}  // namespace

TEST(BedExpansion, closed_form_law_gives_the_analytic_inner_radius)
{
    rfb::AnnularBed bed = paperBed();
    bed.innerRadius = 0.055;
    const ClosedForm f{bed, 3.0, 0.03};
    const double S0 = 0.6 * (0.06 * 0.06 - 0.055 * 0.055) / 2;
    const double expected = 0.03 + std::sqrt(0.03 * 0.03 - 2 * S0);
    const rfb::BedExpansion out = rfb::expandAnnularBed(bed, f.law(), f.u0);
    EXPECT_FALSE(out.elutriates);
    EXPECT_NEAR(out.innerRadius, expected, 1e-7);
    EXPECT_NEAR(out.elutriationRadius, 0.03, 1e-9);
    EXPECT_NEAR(out.surfaceVoidage, 0.03 / expected, 1e-5);
    EXPECT_NEAR(rfb::equilibriumVoidage(bed, f.law(), f.u0 * 0.06 / 0.05, 0.05), 0.03 / 0.05, 1e-9);
}

TEST(BedExpansion, closed_form_law_elutriates_when_the_solids_do_not_fit)
{
    rfb::AnnularBed bed = paperBed();
    bed.innerRadius = 0.05;
    const ClosedForm f{bed, 3.0, 0.054};  // the suspension can only hold r >= 0.054
    const rfb::BedExpansion out = rfb::expandAnnularBed(bed, f.law(), f.u0);
    EXPECT_TRUE(out.elutriates);
    EXPECT_NEAR(out.innerRadius, 0.054, 1e-6);
    EXPECT_NEAR(out.elutriationRadius, 0.054, 1e-9);
}

TEST(BedExpansion, below_the_surface_minimum_fluidization_the_bed_stays_packed)
{
    const rfb::AnnularBed bed = paperBed();
    const double u = 0.99 * rfb::surfaceMinimumFluidization(bed);
    const rfb::BedExpansion out = rfb::expandAnnularBed(bed, rfb::dragErgunWenYu, u);
    EXPECT_NEAR(out.innerRadius, 0.048, 1e-6);
    EXPECT_DOUBLE_EQ(out.surfaceVoidage, 0.4);
    const rfb::BedExpansion still = rfb::expandAnnularBed(bed, rfb::dragErgunWenYu, 0.0);
    EXPECT_NEAR(still.innerRadius, 0.048, 1e-6);
    EXPECT_EQ(still.elutriationRadius, 0.0);
}

TEST(BedExpansion, paper_bed_minimum_fluidization_velocities_by_hand)
{
    // Ergun over the annulus, by hand (python, same formulas): 2.259771611 m/s for the whole
    // bed, 1.897180283 m/s for its surface; Wen & Yu at omega^2 R gives 2.777548 m/s.
    const rfb::AnnularBed bed = paperBed();
    EXPECT_NEAR(rfb::packedAnnulusMinimumFluidization(bed), 2.259771611, 1e-8);
    EXPECT_NEAR(rfb::surfaceMinimumFluidization(bed), 1.897180283, 1e-8);
}

TEST(BedExpansion, paper_bed_at_1_8_umf_expands_almost_to_the_filter)
{
    // The paper's switch (eqs. 5, 6, 13, 14) at u0 = 1.8 u_mf(Wen & Yu, 10 G) = 5.0 m/s:
    // an independent python integration (dr = 1e-7 m) gives r_i = 0.026887 m.
    const rfb::AnnularBed bed = paperBed();
    const rfb::FluidizationInput in{2e-3, 1373.0, 1.205, 1.8e-5, 10 * 9.81};
    const double u0 = 1.8 * rfb::minimumFluidizationVelocity(in);
    const rfb::BedExpansion out = rfb::expandAnnularBed(bed, rfb::dragErgunWenYu, u0);
    EXPECT_FALSE(out.elutriates);
    EXPECT_NEAR(out.innerRadius, 0.026887, 2e-6);
    // a lone particle at rest is held down to about the default filter radius, 0.02 m
    EXPECT_NEAR(out.elutriationRadius, 0.02, 1e-3);
    // at 2.1 u_mf (the paper's other runs) the bed does not fit outside the elutriation radius
    EXPECT_TRUE(rfb::expandAnnularBed(bed, rfb::dragErgunWenYu, 2.1 / 1.8 * u0).elutriates);
}
