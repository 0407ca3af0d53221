#include "StabilityLimits.h"

#include <algorithm>
#include <cmath>

#include "ContactParameters.h"

namespace rfb {

double timeStepRatio(double timeStep, double mass, double stiffness)
{
    return timeStep / vibrationPeriod(mass, stiffness);
}

double verletStableTimeStepRatio(double massFraction)
{
    // T_d = 2 pi sqrt(m/k); omega_eff dt = 2 pi sqrt(1/massFraction) dt/T_d < 2
    return std::sqrt(massFraction) / M_PI;
}

double chainStableTimeStepRatio() { return verletStableTimeStepRatio(0.25); }

double overlapRatio(double radiusI, double radiusJ, double distance)
{
    return (radiusI + radiusJ - distance) / (2.0 * std::min(radiusI, radiusJ));
}

}  // namespace rfb
