#include "SprayCone.h"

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
