// StabilityLimits: the numbers the stability guards of the DEM compare against (paper eq. 17
// and its rule dt < T_d / 10; the explicit integrator's own limit), kept engine-neutral so that
// fix stability/guard and the stability map (validation/stability_map.py) use the same ones.
#pragma once

namespace rfb {

// The paper's rule (after its eq. 17, from Tsuji et al. 1992): a time step below a tenth of the
// vibration period T_d = 2 pi sqrt(m / k_n) for a stable DEM calculation.
constexpr double kPaperTimeStepRatio = 0.1;

// dt / T_d with T_d of paper eq. 17 (mass of one particle, the spring k_n).
double timeStepRatio(double timeStep, double mass, double stiffness);

// The largest dt / T_d (T_d of eq. 17 with the particle's mass m) at which velocity Verlet
// integrates an undamped linear spring on the effective mass m_eff = massFraction m without
// growing: omega dt < 2 with omega = sqrt(k / m_eff) gives dt / T_d < sqrt(massFraction) / pi.
// massFraction 1 for a particle on a wall (0.318), 1/2 for two equal particles (0.225), 1/4 for
// the fastest mode of a chain of equal particles in contact, omega = 2 sqrt(k / m) (0.159).
double verletStableTimeStepRatio(double massFraction);

// The chain's limit, 1 / (2 pi): what a packed bed obeys. The stability map measured the coupled
// bed to finish at dt / T_d = 0.16 and to blow apart at 0.175, for k_n from 500 to 50000 N/m
// (validation/results/stability_map/); fix stability/guard stops above it.
double chainStableTimeStepRatio();

// Overlap of two spheres as a fraction of the smaller diameter, (r_i + r_j - distance) / d_min;
// zero or less when they do not touch.
double overlapRatio(double radiusI, double radiusJ, double distance);

}  // namespace rfb
