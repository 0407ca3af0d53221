#include "SprayCone.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "RotatingFrame.h"

namespace rfb {

SprayCone::SprayCone(const Vector3& apex, const Vector3& axis, double height, double halfAngle)
    : apex_(apex), height_(height), halfAngle_(halfAngle)
{
    const double length = norm(axis);
    if (!(length > 0.0)) throw std::invalid_argument("spray cone axis has zero length");
    if (!(height > 0.0)) throw std::invalid_argument("spray cone height must be > 0");
    if (!(halfAngle > 0.0 && halfAngle < 0.5 * M_PI))
        throw std::invalid_argument("spray cone half-angle must be in (0, 90) degrees");
    axis_ = axis / length;
    tanHalfAngle_ = std::tan(halfAngle);
    cosHalfAngle_ = std::cos(halfAngle);
    sinHalfAngle_ = std::sin(halfAngle);
}

bool SprayCone::contains(const Vector3& point) const
{
    const Vector3 r = point - apex_;
    const double along = dot(r, axis_);
    if (along < 0.0 || along > height_) return false;
    const Vector3 radial = r - axis_ * along;
    const double limit = along * tanHalfAngle_;
    return dot(radial, radial) <= limit * limit;
}

bool SprayCone::withinDistance(const Vector3& point, double margin) const
{
    // With a the coordinate along the axis and rho the distance from it, the cone is
    // {0 <= a <= h, rho cos(t) - a sin(t) <= 0}. Each of the three functions a, -a and
    // rho cos(t) - a sin(t) changes by at most the distance moved (their gradients have unit
    // length), so a point within `margin` of the cone makes each at most `margin` larger than
    // the cone allows.
    const Vector3 r = point - apex_;
    const double along = dot(r, axis_);
    if (along < -margin || along > height_ + margin) return false;
    const Vector3 radial = r - axis_ * along;
    const double rho = std::sqrt(dot(radial, radial));
    return rho * cosHalfAngle_ - along * sinHalfAngle_ <= margin;
}

double SprayCone::reachFromAxis(const Vector3& origin, const Vector3& unitAxis) const
{
    // The distance from a line is convex, so its largest value on the cone (the convex hull of
    // the apex and the base circle) is at the apex or on the base circle. On the circle it is
    // sampled at n points; the distance is 1-Lipschitz and every point of the circle is within
    // an arc of pi b / n of a sample, so adding that keeps the value an upper bound.
    auto distance = [&](const Vector3& p) {
        const Vector3 d = p - origin;
        const Vector3 off = d - unitAxis * dot(d, unitAxis);
        return std::sqrt(dot(off, off));
    };
    Vector3 e1, e2;
    basis(e1, e2);
    const Vector3 centre = apex_ + axis_ * height_;
    const double baseRadius = height_ * tanHalfAngle_;
    const int n = 3600;
    double farthest = distance(apex_);
    for (int k = 0; k < n; ++k) {
        const double phi = 2.0 * M_PI * k / n;
        farthest = std::max(farthest, distance(centre + (e1 * std::cos(phi) + e2 * std::sin(phi)) * baseRadius) +
                                          M_PI * baseRadius / n);
    }
    return farthest;
}

SprayCone SprayCone::inFrame(const RotatingFrame& frame, double angle) const
{
    return SprayCone(frame.labPointToFrame(apex_, angle), frame.labToFrame(axis_, angle), height_,
                     halfAngle_);
}

void SprayCone::basis(Vector3& e1, Vector3& e2) const
{
    // Start from the coordinate axis least aligned with the cone axis: well conditioned.
    const Vector3 a = axis_;
    Vector3 helper{1.0, 0.0, 0.0};
    if (std::fabs(a.y) < std::fabs(a.x) && std::fabs(a.y) <= std::fabs(a.z)) helper = {0.0, 1.0, 0.0};
    else if (std::fabs(a.z) < std::fabs(a.x) && std::fabs(a.z) < std::fabs(a.y)) helper = {0.0, 0.0, 1.0};
    e1 = cross(a, helper);
    e1 = e1 / norm(e1);
    e2 = cross(a, e1);
}

}  // namespace rfb
