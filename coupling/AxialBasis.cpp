#include "AxialBasis.h"

#include <cmath>
#include <stdexcept>

namespace rfb {

AxialBasis::AxialBasis(const Vector3& axis, const Vector3& origin, const Vector3& point)
{
    const double length = norm(axis);
    if (!(length > 0.0)) throw std::invalid_argument("AxialBasis: the axis has zero length");
    axial_ = axis / length;
    const Vector3 offset = point - origin;
    Vector3 radial = offset - axial_ * dot(offset, axial_);
    const double r = norm(radial);
    if (r > 1e-12 * (norm(offset) + 1.0)) {
        radial_ = radial / r;
    } else {
        // on the axis: the perpendicular of the axis nearest to the coordinate axis least
        // aligned with it (a fixed choice)
        const Vector3 pick = std::fabs(axial_.x) <= std::fabs(axial_.y) && std::fabs(axial_.x) <= std::fabs(axial_.z)
                                 ? Vector3{1, 0, 0}
                                 : (std::fabs(axial_.y) <= std::fabs(axial_.z) ? Vector3{0, 1, 0} : Vector3{0, 0, 1});
        radial = pick - axial_ * dot(pick, axial_);
        radial_ = radial / norm(radial);
    }
    tangential_ = cross(axial_, radial_);
}

Vector3 AxialBasis::components(const Vector3& v) const
{
    return {dot(v, radial_), dot(v, tangential_), dot(v, axial_)};
}

Vector3 AxialBasis::vector(const Vector3& c) const
{
    return radial_ * c.x + tangential_ * c.y + axial_ * c.z;
}

}  // namespace rfb
