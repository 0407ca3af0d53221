// Minimum fluidization velocity by Wen & Yu (1966):
//   Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7,  Ar = d^3 rho_f (rho_p - rho_f) a / mu^2,
//   u_mf = Re_mf mu / (rho_f d).
// For the rotating bed the acceleration a is the centrifugal one at the distributor, omega^2 R
// (docs/design.md#u_mf: the `--umf wenyu` option of the RFB drivers); for the conventional bed it
// is g.
#pragma once

namespace rfb {

struct FluidizationInput {
    double diameter;          // m
    double particleDensity;   // kg/m3
    double fluidDensity;      // kg/m3
    double viscosity;         // Pa s
    double acceleration;      // m/s2 pulling the bed onto the distributor
};

double archimedesNumber(const FluidizationInput& in);
double minimumFluidizationVelocity(const FluidizationInput& in);  // m/s, superficial

}  // namespace rfb
