// Drag laws against values computed by hand from the published formulas
// (paper eqs. 5, 6, 13, 14; Di Felice 1994; Beetstra et al. 2007), paper gas and particles.
#include <gtest/gtest.h>

#include <cmath>

#include "DragLaws.h"

namespace {
struct Case {
    double voidage, slip, reynolds, ergun, wenYu, diFelice, beetstra;
};
// eps, |u - V| (m/s), Re, K (kg/s) for Ergun (eq. 13 with 5), Wen-Yu (eq. 14), Di Felice, Beetstra
// (the whole fluid force: Beetstra's F_d / eps)
const Case cases[] = {
    {0.45, 0.5, 30.125, 1.2586732789e-05, 1.59945657596e-05, 4.95517527327e-06, 1.34236582436e-05},
    {0.7, 2.0, 187.4444444, 1.43498121582e-05, 8.06314268922e-06, 5.62029687261e-06, 9.90557353811e-06},
    {0.9, 1.0, 120.5, 5.25634993059e-06, 2.50897563734e-06, 2.43398697813e-06, 3.26391054633e-06},
    {0.99, 5.0, 662.75, 2.23346851455e-05, 4.93195081667e-06, 6.39989760034e-06, 7.82388656971e-06},
};
rfb::DragInput input(const Case& c) { return {c.voidage, c.slip, 2e-3, 1.205, 1.8e-5}; }
}  // namespace

TEST(DragLaws, paper_and_literature_laws_match_hand_values)
{
    for (const Case& c : cases) {
        const rfb::DragInput in = input(c);
        EXPECT_NEAR(rfb::particleReynolds(in), c.reynolds, 1e-6 * c.reynolds);
        EXPECT_NEAR(rfb::dragErgun(in), c.ergun, 1e-9 * c.ergun) << "eps " << c.voidage;
        EXPECT_NEAR(rfb::dragWenYu(in), c.wenYu, 1e-9 * c.wenYu) << "eps " << c.voidage;
        EXPECT_NEAR(rfb::dragDiFelice(in), c.diFelice, 1e-9 * c.diFelice) << "eps " << c.voidage;
        EXPECT_NEAR(rfb::dragBeetstra(in), c.beetstra, 1e-9 * c.beetstra) << "eps " << c.voidage;
    }
}

TEST(DragLaws, paper_switch_is_ergun_up_to_0_8_and_wen_yu_above)
{
    rfb::DragInput in{0.8, 1.0, 2e-3, 1.205, 1.8e-5};
    EXPECT_EQ(rfb::dragErgunWenYu(in), rfb::dragErgun(in));
    in.voidage = 0.800001;
    EXPECT_EQ(rfb::dragErgunWenYu(in), rfb::dragWenYu(in));
}

TEST(DragLaws, wen_yu_coefficient_is_constant_above_re_1000)
{
    EXPECT_DOUBLE_EQ(rfb::wenYuDragCoefficient(2000.0), 0.44);
    EXPECT_NEAR(rfb::wenYuDragCoefficient(1.0), 24 * 1.15, 1e-12);
}

TEST(DragLaws, zero_slip_limits_are_finite_and_continuous)
{
    for (double eps : {0.5, 0.9}) {
        rfb::DragInput still{eps, 0.0, 2e-3, 1.205, 1.8e-5}, creeping = still;
        creeping.slipSpeed = 1e-9;
        EXPECT_NEAR(rfb::dragWenYu(still), rfb::dragWenYu(creeping), 1e-4 * rfb::dragWenYu(still));
        EXPECT_NEAR(rfb::dragDiFelice(still), rfb::dragDiFelice(creeping), 1e-3 * rfb::dragDiFelice(still));
        EXPECT_NEAR(rfb::dragBeetstra(still), rfb::dragBeetstra(creeping), 1e-3 * rfb::dragBeetstra(still));
        EXPECT_TRUE(std::isfinite(rfb::dragErgun(still)));
    }
}

TEST(DragLaws, single_sphere_limit_of_beetstra_is_stokes)
{
    rfb::DragInput in{1.0, 1e-6, 2e-3, 1.205, 1.8e-5};
    EXPECT_NEAR(rfb::dragBeetstra(in), 3 * M_PI * 1.8e-5 * 2e-3, 1e-4 * 3 * M_PI * 1.8e-5 * 2e-3);
}

// Literature points and limits. No tabulated lattice-Boltzmann value of Beetstra et al. (2007)
// was available to this project, so the Beetstra law is checked at its published limits, not at
// table values.
TEST(DragLaws, wen_yu_coefficient_is_schiller_naumann_at_textbook_reynolds_numbers)
{
    // C_D = 24/Re (1 + 0.15 Re^0.687), the textbook Schiller & Naumann (1933) correlation,
    // worked out by hand at Re = 1, 10, 100, 1000: 27.6, 4.1511, 1.0917, 0.43829 (formula values,
    // not measured drag data). The paper's eq. 6 is this form up to Re = 1000.
    const double reynolds[] = {1, 10, 100, 1000}, expected[] = {27.6, 4.151066, 1.091731, 0.4382881};
    for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(rfb::wenYuDragCoefficient(reynolds[i]), expected[i], 1e-6 * expected[i]) << "Re " << reynolds[i];
}

TEST(DragLaws, single_sphere_creeping_flow_limits)
{
    // eps = 1, Re -> 0: Stokes' 3 pi mu d for Wen & Yu (C_D -> 24/Re) and Beetstra (F -> 1);
    // Di Felice's (1994) C_D = (0.63 + 4.8/sqrt(Re))^2 (Dallavalle's form) tends to
    // 4.8^2/Re = 23.04/Re, i.e. 0.96 Stokes.
    const rfb::DragInput in{1.0, 0.0, 2e-3, 1.205, 1.8e-5};  // zero slip: the laws' Re = 0 branches
    const double stokes = 3 * M_PI * 1.8e-5 * 2e-3;
    EXPECT_NEAR(rfb::dragWenYu(in), stokes, 1e-6 * stokes);
    EXPECT_NEAR(rfb::dragBeetstra(in), stokes, 1e-6 * stokes);
    EXPECT_NEAR(rfb::dragDiFelice(in), 0.96 * stokes, 1e-3 * stokes);
}

TEST(DragLaws, beetstra_stokes_regime_is_carman_kozeny_in_a_dense_bed)
{
    // Beetstra et al. (2007, AIChE J. 53:489), Re -> 0: F = 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt phi)
    // with their drag F_d = 3 pi mu d eps |u - V| F (model A's); the law gives the whole fluid
    // force F_d / eps. A packed bed's drop n F_d / eps with the first term alone is Carman-Kozeny,
    // dP/L = 180 mu phi^2 U / (eps^3 d^2), U = eps |u - V| (written here from n = phi / V_p), so at
    // phi = 0.6 the ratio is F / (10 phi/eps^2) = 1.0092 (by hand).
    const double phi = 0.6, eps = 1 - phi, mu = 1.8e-5, d = 2e-3, slip = 1e-9;
    const rfb::DragInput in{eps, slip, d, 1.205, mu};
    const double vp = M_PI / 6 * d * d * d;
    const double carmanKozeny = 180 * mu * phi * phi * eps * slip / (eps * eps * eps * d * d) * vp / phi;
    EXPECT_NEAR(rfb::dragBeetstra(in) * slip / carmanKozeny, 1.0092241, 1e-6);
    // Against the paper's Ergun (eq. 13 with eq. 5, viscous term only at this slip, also the whole
    // force): Carman's 180 over Ergun's 150. (Before 2026-12-15 the law returned F_d itself, eps
    // times this: Beetstra runs had an eps-times-too-weak drag in both models.)
    EXPECT_NEAR(rfb::dragBeetstra(in) / rfb::dragErgun(in), 1.2 * 1.0092241, 1e-5);
}

#include "MinimumFluidization.h"

TEST(MinimumFluidization, wen_yu_for_the_paper_particles)
{
    // Hand values: Ar = d^3 rho_f (rho_p - rho_f) a / mu^2; Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7.
    rfb::FluidizationInput in{2e-3, 1373.0, 1.205, 1.8e-5, 9.81};
    EXPECT_NEAR(rfb::archimedesNumber(in), 400396.476, 1e-3);
    EXPECT_NEAR(rfb::minimumFluidizationVelocity(in), 0.735544136, 1e-8);
    in.acceleration = 10 * 9.81;  // 10 G at the distributor
    EXPECT_NEAR(rfb::minimumFluidizationVelocity(in), 2.777548295, 1e-8);
}

#include "MomentumExchange.h"

// Half the particles carry an interpolation offset of the gas velocity: still balanced.
TEST(MomentumExchange, particle_forces_balance_the_gas_to_round_off)
{
    const rfb::DragLaw law = rfb::dragLawByName("ErgunWenYu");
    ASSERT_NE(law, nullptr);
    EXPECT_EQ(rfb::dragLawByName("Stokes"), nullptr);
    rfb::MomentumExchange exchange(law, 1.205, 1.8e-5);
    std::vector<rfb::ExchangeParticle> particles;
    unsigned seed = 3;
    auto uniform = [&seed]() { seed = seed * 1664525u + 1013904223u; return (seed >> 8) / 16777216.0; };
    const int cells = 50;
    for (int j = 0; j < 5000; ++j)
        particles.push_back({int(uniform() * cells) % cells, {uniform() - 0.5, uniform(), -uniform()}, 2e-3,
                             j % 2 ? rfb::Vector3{0.1 * uniform(), -0.2 * uniform(), 0.0} : rfb::Vector3{}});
    std::vector<double> voidage(cells);
    std::vector<rfb::Vector3> before(cells), after(cells);
    for (int c = 0; c < cells; ++c) {
        voidage[c] = 0.4 + 0.6 * c / cells;
        before[c] = {0.0, 3.0 * uniform(), 0.2};
        after[c] = before[c] + rfb::Vector3{0.01, -0.02, 0.03};
    }
    exchange.computeCoefficients(particles, voidage, before, cells);
    const auto forces = exchange.particleForces(particles, after);
    rfb::Vector3 onParticles;
    for (const auto& f : forces) onParticles += f;
    const rfb::Vector3 onGas = exchange.totalGasForce(after);
    const double scale = rfb::norm(onParticles);
    EXPECT_GT(scale, 0.0);
    EXPECT_LT(rfb::norm(onParticles + onGas), 1e-12 * scale) << "particles " << onParticles.y << " gas " << onGas.y;
}
