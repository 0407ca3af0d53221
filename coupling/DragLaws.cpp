#include "DragLaws.h"

#include <cmath>

namespace rfb {

double particleVolume(double diameter) { return M_PI / 6.0 * diameter * diameter * diameter; }

double particleReynolds(const DragInput& in)
{
    return in.fluidDensity * in.voidage * in.diameter * in.slipSpeed / in.viscosity;
}

double ergunVolumetricCoefficient(const DragInput& in)
{
    const double solid = 1.0 - in.voidage;
    return 150.0 * solid * solid / in.voidage * in.viscosity / (in.diameter * in.diameter) +
           1.75 * solid * in.fluidDensity * in.slipSpeed / in.diameter;
}

double dragErgun(const DragInput& in)
{
    const double solid = 1.0 - in.voidage;
    if (solid <= 0.0) return 0.0;  // no particle, no Ergun: the caller should use Wen & Yu
    return ergunVolumetricCoefficient(in) * particleVolume(in.diameter) / (in.voidage * solid);
}

double wenYuDragCoefficient(double reynolds)
{
    if (reynolds > 1000.0) return 0.44;
    return 24.0 * (1.0 + 0.15 * std::pow(reynolds, 0.687)) / reynolds;
}

double dragWenYu(const DragInput& in)
{
    const double reynolds = particleReynolds(in);
    if (reynolds <= 0.0) {
        // Stokes limit of C_D |u - V|: 24 mu / (rho eps d), finite at zero slip.
        return M_PI / 8.0 * 24.0 * in.viscosity / (in.voidage * in.diameter) *
               std::pow(in.voidage, -2.65) * in.diameter * in.diameter;
    }
    return M_PI / 8.0 * wenYuDragCoefficient(reynolds) * in.fluidDensity *
           std::pow(in.voidage, -2.65) * in.slipSpeed * in.diameter * in.diameter;
}

double dragErgunWenYu(const DragInput& in)
{
    return in.voidage <= 0.8 ? dragErgun(in) : dragWenYu(in);
}

double dragDiFelice(const DragInput& in)
{
    const double reynolds = particleReynolds(in);
    const double area = M_PI / 4.0 * in.diameter * in.diameter;
    if (reynolds <= 0.0) {
        // Zero slip: C_D |u - V| tends to 4.8^2 mu / (rho eps d) and chi to 3.7.
        const double cdTimesSlip = 4.8 * 4.8 * in.viscosity / (in.fluidDensity * in.voidage * in.diameter);
        return 0.5 * cdTimesSlip * in.fluidDensity * area * in.voidage * in.voidage * std::pow(in.voidage, -3.7);
    }
    const double cd = std::pow(0.63 + 4.8 / std::sqrt(reynolds), 2);
    const double logRe = std::log10(reynolds);
    const double chi = 3.7 - 0.65 * std::exp(-0.5 * (1.5 - logRe) * (1.5 - logRe));
    return 0.5 * cd * in.fluidDensity * area * in.voidage * in.voidage * in.slipSpeed *
           std::pow(in.voidage, -chi);
}

double dragBeetstra(const DragInput& in)
{
    const double phi = 1.0 - in.voidage, eps = in.voidage;
    const double reynolds = particleReynolds(in);
    double f = 10.0 * phi / (eps * eps) + eps * eps * (1.0 + 1.5 * std::sqrt(phi));
    if (reynolds > 0.0) {
        f += 0.413 * reynolds / (24.0 * eps * eps) *
             (1.0 / eps + 3.0 * eps * phi + 8.4 * std::pow(reynolds, -0.343)) /
             (1.0 + std::pow(10.0, 3.0 * phi) * std::pow(reynolds, -0.5 * (1.0 + 4.0 * phi)));
    }
    // Beetstra's drag is F_d = 3 pi mu d eps (u - V) F, the force that leaves eps grad p in the
    // gas (model A's). The laws here give the whole fluid force (model B's; MomentumExchange
    // multiplies by eps for model A), F_d / eps: a packed bed then gets Carman-Kozeny's drop,
    // 180 mu U phi^2 / (eps^3 d^2) at Re -> 0, in both models (docs/verification-coupling.md).
    return 3.0 * M_PI * in.viscosity * in.diameter * f;
}

}  // namespace rfb
