#include "BedExpansion.h"

#include <cmath>

namespace rfb {

namespace {

// Fluid force on a particle at rest in the frame, minus its apparent weight, at voidage eps.
double excessForce(const AnnularBed& bed, const DragCoefficient& drag, double superficial, double r, double eps)
{
    const double interstitial = superficial / eps;
    const DragInput in{eps, interstitial, bed.diameter, bed.fluidDensity, bed.viscosity};
    const double volume = particleVolume(bed.diameter);
    const double weight = (bed.particleDensity - bed.fluidDensity) * volume * bed.omega * bed.omega * r;
    return drag(in) * interstitial - weight;
}

// Largest voidage below 1 the bisection reports: a layer this dilute is a lone particle.
constexpr double kDilute = 1.0 - 1e-9;

// Positive root of a x^2 + b x = c (a, b, c >= 0, not both a and b zero).
double positiveRoot(double a, double b, double c)
{
    if (a == 0.0) return c / b;
    return 2.0 * c / (b + std::sqrt(b * b + 4.0 * a * c));
}

}  // namespace

double equilibriumVoidage(const AnnularBed& bed, const DragCoefficient& drag, double superficial, double r)
{
    if (excessForce(bed, drag, superficial, r, bed.packedVoidage) <= 0.0) return bed.packedVoidage;
    if (excessForce(bed, drag, superficial, r, kDilute) > 0.0) return 1.0;
    // The force falls with eps for every law here (a jump down, as the paper's switch at 0.8,
    // leaves the layer at the jump): bisection to the crossing.
    double lo = bed.packedVoidage, hi = kDilute;
    for (int k = 0; k < 80; ++k) {
        const double mid = 0.5 * (lo + hi);
        (excessForce(bed, drag, superficial, r, mid) > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

BedExpansion expandAnnularBed(const AnnularBed& bed, const DragCoefficient& drag, double u0)
{
    const double R = bed.outerRadius;
    const auto held = [&](double r) { return excessForce(bed, drag, u0 * R / r, r, kDilute) <= 0.0; };
    BedExpansion out{bed.innerRadius, 0.0, bed.packedVoidage, false};
    // elutriation radius: held above it, not below (gas speed ~ 1/r, weight ~ r)
    if (!held(R)) {
        out.elutriationRadius = R;
    } else if (!held(1e-6 * R)) {
        double lo = 1e-6 * R, hi = R;
        for (int k = 0; k < 80; ++k) {
            const double mid = 0.5 * (lo + hi);
            (held(mid) ? hi : lo) = mid;
        }
        out.elutriationRadius = hi;
    }
    // Fill layers inward from R (midpoint rule on d(solids) = (1 - eps) r dr) until the packed
    // bed's solids (1 - eps_p)(R^2 - r_i^2)/2 are placed.
    const double solids = (1.0 - bed.packedVoidage) * (R * R - bed.innerRadius * bed.innerRadius) / 2.0;
    const int layers = 200000;
    const double dr = R / layers;
    double placed = 0.0, r = R;
    while (r > dr) {
        const double mid = r - 0.5 * dr;
        const double eps = equilibriumVoidage(bed, drag, u0 * R / mid, mid);
        if (eps >= 1.0) {
            out.innerRadius = r;
            out.elutriates = true;
            return out;
        }
        const double layer = (1.0 - eps) * mid * dr;
        out.surfaceVoidage = eps;
        if (placed + layer >= solids) {
            out.innerRadius = r - dr * (solids - placed) / layer;
            return out;
        }
        placed += layer;
        r -= dr;
    }
    out.innerRadius = 0.0;
    return out;
}

double packedAnnulusMinimumFluidization(const AnnularBed& bed)
{
    const double e = bed.packedVoidage, R = bed.outerRadius, ri = bed.innerRadius, d = bed.diameter;
    const double viscous = 150.0 * (1 - e) * (1 - e) * bed.viscosity / (e * e * e * d * d) * R * std::log(R / ri);
    const double inertial = 1.75 * (1 - e) * bed.fluidDensity / (e * e * e * d) * R * R * (1.0 / ri - 1.0 / R);
    const double weight = (1 - e) * (bed.particleDensity - bed.fluidDensity) * bed.omega * bed.omega * (R * R - ri * ri) / 2.0;
    return positiveRoot(inertial, viscous, weight);
}

double surfaceMinimumFluidization(const AnnularBed& bed)
{
    const double e = bed.packedVoidage, R = bed.outerRadius, ri = bed.innerRadius, d = bed.diameter;
    const double viscous = 150.0 * (1 - e) * (1 - e) * bed.viscosity / (e * e * e * d * d) * R / ri;
    const double inertial = 1.75 * (1 - e) * bed.fluidDensity / (e * e * e * d) * (R / ri) * (R / ri);
    const double weight = (1 - e) * (bed.particleDensity - bed.fluidDensity) * bed.omega * bed.omega * ri;
    return positiveRoot(inertial, viscous, weight);
}

}  // namespace rfb
