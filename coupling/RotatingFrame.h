// RotatingFrame: kinematics of a frame turning at constant angular velocity omega about an
// axis through `origin`, as seen by the particles that live in it.
//
// In the frame a particle feels, besides the real forces, the centrifugal acceleration
// -w x (w x r) and the Coriolis acceleration -2 w x v (r = x - origin). The paper (eqs. 15, 16)
// writes the same physics in inertial cylindrical coordinates (its "centrifugal" m V_theta^2/r
// and "Coriolis" -2 m V_r V_theta / r are coordinate terms); in Cartesian frame coordinates
// these two terms are all that change.
//
// The DEM integrator splits each step into kick (real forces, half step), drift, kick
// (Strang splitting, second order). FreeFlight advances a particle by the exact free flight
// in the frame, so that a particle on which no real force acts follows the lab straight line
// to round-off, whatever the step. With both terms on, the free flight is a lab straight line
// (or parabola, with lab gravity) seen from the turning frame; with one term alone it is the
// analytic solution of that term alone.
#pragma once

#include "Vector3.h"

namespace rfb {

class RotatingFrame {
public:
    RotatingFrame(const Vector3& omega, const Vector3& origin, bool centrifugal = true,
                  bool coriolis = true);

    const Vector3& omega() const { return omega_; }
    const Vector3& origin() const { return origin_; }
    double rate() const { return rate_; }          // |omega|, rad/s
    const Vector3& axis() const { return axis_; }  // omega / |omega| (0 when at rest)
    bool centrifugal() const { return centrifugal_; }
    bool coriolis() const { return coriolis_; }
    // True when the frame adds nothing to the particle motion.
    bool inert() const { return rate_ == 0.0 || (!centrifugal_ && !coriolis_); }
    // True for the physical frame (both terms), where lab gravity can ride in the free flight.
    bool complete() const { return rate_ > 0.0 && centrifugal_ && coriolis_; }

    Vector3 centrifugalAcceleration(const Vector3& x) const;  // -w x (w x (x - origin))
    Vector3 coriolisAcceleration(const Vector3& v) const;     // -2 w x v

    // A vector fixed in the lab, seen in a frame that has turned by `angle` since it
    // coincided with the lab: it turns at -omega.
    Vector3 labToFrame(const Vector3& labVector, double angle) const;
    Vector3 frameToLab(const Vector3& frameVector, double angle) const;
    // Same for points: the frame turns about `origin`.
    Vector3 labPointToFrame(const Vector3& labPoint, double angle) const;
    Vector3 framePointToLab(const Vector3& framePoint, double angle) const;

    // Jacobi integral per unit mass, 0.5 |v|^2 - 0.5 |w x r|^2: conserved by free flight
    // in the frame (no real force), the check that the centrifugal term has no drift.
    double jacobiIntegral(const Vector3& x, const Vector3& v) const;

private:
    Vector3 omega_, origin_, axis_;
    double rate_;
    bool centrifugal_, coriolis_;
};

// The exact free flight over one fixed time step, with the trigonometry done once per step
// size rather than once per particle.
class FreeFlight {
public:
    FreeFlight(const RotatingFrame& frame, double dt);

    double dt() const { return dt_; }

    // Advance position and velocity (frame components) over dt. `labAcceleration` is a uniform
    // lab acceleration (gravity) in frame components at the start of the step; it is exact
    // when the frame is complete() or inert(); otherwise pass zero and apply it as a force.
    void advance(Vector3& x, Vector3& v, const Vector3& labAcceleration = {}) const;

    // A particle's spin relative to the frame: without torque it is a lab-fixed vector minus
    // omega, so in frame components it turns at -omega (the rotational Coriolis term).
    Vector3 turnSpin(const Vector3& spin) const { return turn_.apply(spin); }

private:
    enum class Mode { Inert, Complete, CoriolisOnly, CentrifugalOnly };
    Mode mode_;
    RotatingFrame frame_;
    double dt_;
    Rotation turn_;          // by -|w| dt: lab vectors seen from the frame after one step
    Rotation coriolisTurn_;  // by -2|w| dt: the Coriolis-only velocity rotation
    double coriolisSin_ = 0.0, coriolisCos_ = 1.0;      // sin(-2|w|dt)/(-2|w|), (1-cos)/(-2|w|)
    double coshStep_ = 1.0, sinhStep_ = 0.0;            // cosh(|w|dt), sinh(|w|dt)
};

}  // namespace rfb
