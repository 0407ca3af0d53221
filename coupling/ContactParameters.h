// ContactParameters: the linear spring-dashpot numbers of the paper (Table 2, eqs. 12, 17, 18).
#pragma once

#include <cmath>

namespace rfb {

// Paper eq. 12, damping coefficient (kg/s) of a dashpot that gives restitution e to a linear
// spring k. The paper prints sqrt(pi^2 + ln e) in the denominator; the standard form
// (Tsuji et al. 1992, the paper's ref. 7) has ln^2 e, which is what gives e back, so we use it.
// effectiveMass is the pair's reduced mass: m/2 for two equal particles, m against a wall.
inline double dampingFromRestitution(double restitution, double effectiveMass, double stiffness)
{
    const double logE = std::log(restitution);
    return -2.0 * logE / std::sqrt(M_PI * M_PI + logE * logE) * std::sqrt(effectiveMass * stiffness);
}

// Paper eq. 17, vibration period of the mass-spring system.
inline double vibrationPeriod(double mass, double stiffness)
{
    return 2.0 * M_PI * std::sqrt(mass / stiffness);
}

// Paper eq. 18 (Mikami), dimensionless maximum overlap delta/d of an undamped collision of
// relative speed |V|.
inline double maximumOverlapRatio(double diameter, double density, double stiffness, double speed)
{
    return std::sqrt(M_PI * diameter * density / (6.0 * stiffness)) * speed;
}

inline double sphereMass(double diameter, double density)
{
    return M_PI / 6.0 * diameter * diameter * diameter * density;
}

}  // namespace rfb
