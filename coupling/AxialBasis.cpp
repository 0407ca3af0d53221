#include "AxialBasis.h"

#include <cmath>
#include <stdexcept>

namespace rfb {

UnitAxis::UnitAxis(const Vector3& axis)
{
    const double length = norm(axis);
    if (!(length > 0.0)) throw std::invalid_argument("AxialBasis: the axis has zero length");
    direction = axis / length;
}

void AxialBasis::onAxis()
{
    // the perpendicular of the axis nearest to the coordinate axis least aligned with it (a
    // fixed choice)
    const Vector3 pick = std::fabs(axial_.x) <= std::fabs(axial_.y) && std::fabs(axial_.x) <= std::fabs(axial_.z)
                             ? Vector3{1, 0, 0}
                             : (std::fabs(axial_.y) <= std::fabs(axial_.z) ? Vector3{0, 1, 0} : Vector3{0, 0, 1});
    const Vector3 radial = pick - axial_ * dot(pick, axial_);
    radial_ = radial / norm(radial);
}

}  // namespace rfb
