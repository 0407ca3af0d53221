// Homogeneous expansion of an annular bed in the centrifugal field of a rotating fluidized bed.
//
// Gas enters at the distributor r = R with the superficial velocity u0 and flows radially
// inward, so U(r) = u0 R / r grows inward while the apparent weight of a particle,
// (m - rho_f V_p) omega^2 r, shrinks: an RFB fluidizes from its free surface outward, and a
// particle carried far enough inward meets gas it cannot fall back through. At rest in the
// frame the fluid force on a particle is K(eps, U/eps) U/eps whatever the gas model (model A
// adds the pressure-gradient force -V_p grad p to eps K u, model B puts it all in K). Here each
// layer takes the voidage at which that force equals its weight (packed if even the packed
// voidage cannot hold it), and the layers fill inward from R until they hold the bed's solids.
//   - elutriation radius: where the drag at eps -> 1 equals the weight; no suspension inside.
//   - expanded inner radius: where the solids run out, or the elutriation radius if first.
// Also the two minimum fluidization velocities of the packed annulus (Ergun, paper eq. 5,
// integrated with U = u0 R / r): the whole bed (the drop equals the bed's weight) and the
// surface (the local gradient at r_i equals the local weight).
#pragma once

#include <functional>

#include "DragLaws.h"

namespace rfb {

// Per-particle drag coefficient K (kg/s) of a DragInput, F = K (u - V): dragErgunWenYu etc.
using DragCoefficient = std::function<double(const DragInput&)>;

struct AnnularBed {
    double outerRadius;       // R, the distributor, m
    double innerRadius;       // r_i of the packed bed, m
    double packedVoidage;     // eps of the packed bed
    double omega;             // rad/s
    double diameter;          // m
    double particleDensity;   // kg/m3
    double fluidDensity;      // kg/m3
    double viscosity;         // Pa s
};

struct BedExpansion {
    double innerRadius;        // expanded bed's inner radius, m
    double elutriationRadius;  // drag at eps -> 1 equals the weight here, m (0: nowhere in (0, R])
    double surfaceVoidage;     // voidage of the innermost layer
    bool elutriates;           // the solids did not fit outside the elutriation radius
};

// Voidage in [packedVoidage, 1) at which the drag at U (superficial) equals the weight at r;
// packedVoidage if the packed layer is not lifted, 1 if not even a lone particle is held.
double equilibriumVoidage(const AnnularBed& bed, const DragCoefficient& drag, double superficial, double r);

BedExpansion expandAnnularBed(const AnnularBed& bed, const DragCoefficient& drag, double u0);

// Ergun over the packed annulus: u0 at which the pressure drop equals the bed's weight
// (1 - eps)(rho_p - rho_f) omega^2 (R^2 - r_i^2) / 2, and at which the gradient at r_i equals
// the local weight (1 - eps)(rho_p - rho_f) omega^2 r_i.
double packedAnnulusMinimumFluidization(const AnnularBed& bed);
double surfaceMinimumFluidization(const AnnularBed& bed);

}  // namespace rfb
