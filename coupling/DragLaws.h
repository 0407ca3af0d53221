// Drag laws for the particle-gas momentum exchange.
//
// Every law gives the per-particle drag coefficient K (kg/s) such that the drag force on one
// particle is F = K (u - V), u the gas velocity (interstitial) and V the particle velocity.
// The gas receives -F for each particle (momentum exchange balance). With the paper's centre
// voidage, n_c V_p = (1 - eps) dV in a cell, which links the paper's volumetric force f_i
// (eqs. 5, 6) to the per-particle force (eqs. 13, 14).
#pragma once

namespace rfb {

struct DragInput {
    double voidage;       // eps, gas volume fraction at the particle (0 < eps <= 1)
    double slipSpeed;     // |u - V|, m/s
    double diameter;      // d_p, m
    double fluidDensity;  // rho_f, kg/m3
    double viscosity;     // mu_f, Pa s
};

double particleVolume(double diameter);

// Particle Reynolds number of the paper (eq. 6): rho_f eps d |u - V| / mu.
double particleReynolds(const DragInput& in);

// Paper eq. 5 (Ergun, dense phase): volumetric coefficient beta (kg/m3/s), f_i = beta (u - V).
double ergunVolumetricCoefficient(const DragInput& in);
// Paper eq. 13 with eq. 5: F = f_i dV / (eps n_c) = beta V_p / (eps (1 - eps)) (u - V).
double dragErgun(const DragInput& in);
// Paper eq. 6 drag coefficient (Schiller-Naumann up to Re = 1000, 0.44 above).
double wenYuDragCoefficient(double reynolds);
// Paper eq. 14 (Wen & Yu, dilute phase): F = pi/8 C_D rho_f eps^-2.65 |u - V| d^2 (u - V).
double dragWenYu(const DragInput& in);
// The paper's switch: Ergun for eps <= 0.8, Wen & Yu above (eqs. 5, 6).
double dragErgunWenYu(const DragInput& in);
// Di Felice (1994): F = 1/2 C_D rho_f pi d^2/4 eps^2 |u - V| (u - V) eps^-chi,
// C_D = (0.63 + 4.8 / sqrt(Re))^2, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2).
double dragDiFelice(const DragInput& in);
// Beetstra, van der Hoef & Kuipers (2007): their drag F_d = 3 pi mu d eps (u - V) F(phi, Re),
// phi = 1 - eps, is model A's (eps grad p in the gas); the whole fluid force is F_d / eps.
double dragBeetstra(const DragInput& in);

}  // namespace rfb
