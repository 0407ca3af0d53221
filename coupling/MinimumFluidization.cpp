#include "MinimumFluidization.h"

#include <cmath>

namespace rfb {

double archimedesNumber(const FluidizationInput& in)
{
    return in.diameter * in.diameter * in.diameter * in.fluidDensity *
           (in.particleDensity - in.fluidDensity) * in.acceleration / (in.viscosity * in.viscosity);
}

double minimumFluidizationVelocity(const FluidizationInput& in)
{
    const double reynolds = std::sqrt(33.7 * 33.7 + 0.0408 * archimedesNumber(in)) - 33.7;
    return reynolds * in.viscosity / (in.fluidDensity * in.diameter);
}

}  // namespace rfb
