#include "RotatingFrame.h"

#include <cmath>

namespace rfb {

RotatingFrame::RotatingFrame(const Vector3& omega, const Vector3& origin, bool centrifugal,
                             bool coriolis)
    : omega_(omega), origin_(origin), rate_(norm(omega)), centrifugal_(centrifugal),
      coriolis_(coriolis)
{
    axis_ = rate_ > 0.0 ? omega_ / rate_ : Vector3{};
}

Vector3 RotatingFrame::centrifugalAcceleration(const Vector3& x) const
{
    return -cross(omega_, cross(omega_, x - origin_));
}

Vector3 RotatingFrame::coriolisAcceleration(const Vector3& v) const
{
    return -2.0 * cross(omega_, v);
}

Vector3 RotatingFrame::labToFrame(const Vector3& labVector, double angle) const
{
    return rate_ > 0.0 ? rotate(labVector, axis_, -angle) : labVector;
}

Vector3 RotatingFrame::frameToLab(const Vector3& frameVector, double angle) const
{
    return rate_ > 0.0 ? rotate(frameVector, axis_, angle) : frameVector;
}

Vector3 RotatingFrame::labPointToFrame(const Vector3& labPoint, double angle) const
{
    return origin_ + labToFrame(labPoint - origin_, angle);
}

Vector3 RotatingFrame::framePointToLab(const Vector3& framePoint, double angle) const
{
    return origin_ + frameToLab(framePoint - origin_, angle);
}

double RotatingFrame::jacobiIntegral(const Vector3& x, const Vector3& v) const
{
    const Vector3 wr = cross(omega_, x - origin_);
    return 0.5 * dot(v, v) - 0.5 * dot(wr, wr);
}

FreeFlight::FreeFlight(const RotatingFrame& frame, double dt) : frame_(frame), dt_(dt)
{
    const double rate = frame.rate();
    if (frame.inert()) mode_ = Mode::Inert;
    else if (frame.complete()) mode_ = Mode::Complete;
    else if (frame.coriolis()) mode_ = Mode::CoriolisOnly;
    else mode_ = Mode::CentrifugalOnly;
    if (rate > 0.0) turn_ = Rotation::about(frame.axis(), -rate * dt);
    if (mode_ == Mode::CoriolisOnly) {
        const double spin = -2.0 * rate, angle = spin * dt;
        coriolisTurn_ = Rotation::about(frame.axis(), angle);
        coriolisSin_ = std::sin(angle) / spin;
        coriolisCos_ = (1.0 - std::cos(angle)) / spin;
    }
    if (mode_ == Mode::CentrifugalOnly) {
        coshStep_ = std::cosh(rate * dt);
        sinhStep_ = std::sinh(rate * dt);
    }
}

void FreeFlight::advance(Vector3& x, Vector3& v, const Vector3& labAcceleration) const
{
    const Vector3& origin = frame_.origin();
    const Vector3& axis = frame_.axis();
    switch (mode_) {
    case Mode::Inert:
        x += v * dt_ + labAcceleration * (0.5 * dt_ * dt_);
        v += labAcceleration * dt_;
        return;
    case Mode::Complete: {
        // The lab frame that coincides with the rotating frame at the start of the step: the
        // particle moves on its lab parabola, then is looked at from the frame that has
        // turned by |w| dt meanwhile.
        const Vector3 r = x - origin;
        const Vector3 labVelocity = v + cross(frame_.omega(), r);
        const Vector3 rLab = r + labVelocity * dt_ + labAcceleration * (0.5 * dt_ * dt_);
        const Vector3 rFrame = turn_.apply(rLab);
        x = origin + rFrame;
        v = turn_.apply(labVelocity + labAcceleration * dt_) - cross(frame_.omega(), rFrame);
        return;
    }
    case Mode::CoriolisOnly: {
        // dv/dt = -2 w x v turns the perpendicular velocity at -2|w| (a helix).
        const Vector3 vParallel = axis * dot(axis, v);
        const Vector3 vPerp = v - vParallel;
        x += vParallel * dt_ + vPerp * coriolisSin_ + cross(axis, vPerp) * coriolisCos_;
        // A rounded rotation matrix is orthogonal only to ~1e-16, the same error every
        // step: restoring |vPerp| keeps the kinetic energy free of that systematic drift.
        // The ratio is taken in extended precision: in double it rounds to 1 and the bias stays.
        const Vector3 vPerpEnd = coriolisTurn_.apply(vPerp);
        using Wide = long double;
        const Wide before = Wide(vPerp.x) * vPerp.x + Wide(vPerp.y) * vPerp.y + Wide(vPerp.z) * vPerp.z;
        const Wide after = Wide(vPerpEnd.x) * vPerpEnd.x + Wide(vPerpEnd.y) * vPerpEnd.y +
                           Wide(vPerpEnd.z) * vPerpEnd.z;
        const Wide scale = after > 0 ? std::sqrt(before / after) : Wide(1);
        v = {static_cast<double>(vParallel.x + vPerpEnd.x * scale),
             static_cast<double>(vParallel.y + vPerpEnd.y * scale),
             static_cast<double>(vParallel.z + vPerpEnd.z * scale)};
        return;
    }
    case Mode::CentrifugalOnly: {
        // The perpendicular offset obeys r'' = |w|^2 r (cosh/sinh); the axial motion is free.
        const double rate = frame_.rate();
        const Vector3 r = x - origin;
        const Vector3 rParallel = axis * dot(axis, r), rPerp = r - rParallel;
        const Vector3 vParallel = axis * dot(axis, v), vPerp = v - vParallel;
        x = origin + rParallel + vParallel * dt_ + rPerp * coshStep_ + vPerp * (sinhStep_ / rate);
        v = vParallel + rPerp * (rate * sinhStep_) + vPerp * coshStep_;
        return;
    }
    }
}

}  // namespace rfb
