// AxialBasis: the cylindrical basis (radial, tangential, axial) of a point about an axis, and a
// vector's components in it.
//
// Why: the gas force on a particle is set once per coupling interval and held over its DEM
// steps. Held in fixed Cartesian components it does not turn with a particle that travels round
// the vessel axis: after an angle d the radial force -F e_r(0) has a tangential part F sin d
// along the motion, a torque about the axis that the gas never gave (it took -F e_r, no torque).
// In the lab frame the whole RFB bed travels at omega R, so over a 10-step interval the bed is
// pushed forward by about F omega (5 dt) = 0.3 % of its centrifugal weight, some 40 % of the gas's
// own drive (docs/verification-coupling.md#the-lab-frame-bed-runs-further-ahead-than-the-rotating-frame-bed).
// Held in the particle's axial basis, the force turns with it: the torque about the axis is
// what the gas gave, in either frame, and a force along the axis stays along it.
#pragma once

#include <cmath>

#include "Vector3.h"

namespace rfb {

// An axis made unit once, axis / |axis| (any length > 0, else std::invalid_argument). Why: fix
// cfd/force builds a basis for every particle at every DEM step; built from the raw axis, with
// the axis normalised each time and out of line, the bases took 8.5 % of a coupled run's samples
// (docs/work-precision.md#in-the-coupled-bed-the-neighbour-builds).
struct UnitAxis {
    explicit UnitAxis(const Vector3& axis);
    Vector3 direction;
};

class AxialBasis {
public:
    // The basis at `point` about the line through `origin` along `axis` (any length > 0).
    // On the axis itself (radial distance below 1e-12 of |point - origin| + 1) the radial
    // direction is undefined: a fixed perpendicular of the axis is taken, the same every time,
    // so that a particle that stays there keeps its force.
    AxialBasis(const Vector3& axis, const Vector3& origin, const Vector3& point)
        : AxialBasis(UnitAxis(axis), origin, point) {}
    // The same basis, bit for bit, from the axis made unit once (inline: the per-particle path).
    AxialBasis(const UnitAxis& axis, const Vector3& origin, const Vector3& point);

    const Vector3& radial() const { return radial_; }          // e_r, unit, perpendicular to the axis
    const Vector3& tangential() const { return tangential_; }  // e_t = e_a x e_r
    const Vector3& axial() const { return axial_; }            // e_a, unit

    // (v . e_r, v . e_t, v . e_a)
    Vector3 components(const Vector3& v) const;
    // c.x e_r + c.y e_t + c.z e_a
    Vector3 vector(const Vector3& c) const;

private:
    void onAxis();  // the fixed perpendicular of the axis as radial_
    Vector3 radial_, tangential_, axial_;
};

inline AxialBasis::AxialBasis(const UnitAxis& axis, const Vector3& origin, const Vector3& point)
    : axial_(axis.direction)
{
    const Vector3 offset = point - origin;
    const double along = dot(offset, axial_);
    const Vector3 radial = offset - axial_ * along;
    const double r = norm(radial);
    // The test is r > 1e-12 (|offset| + 1). Since |offset| <= r + |along|, the first bound
    // settles it without a second square root for every point off the axis; the exact one
    // decides the rest.
    if (r > 1e-12 * (r + std::fabs(along) + 1.0) || r > 1e-12 * (norm(offset) + 1.0))
        radial_ = radial / r;
    else
        onAxis();
    tangential_ = cross(axial_, radial_);
}

inline Vector3 AxialBasis::components(const Vector3& v) const
{
    return {dot(v, radial_), dot(v, tangential_), dot(v, axial_)};
}

inline Vector3 AxialBasis::vector(const Vector3& c) const
{
    return radial_ * c.x + tangential_ * c.y + axial_ * c.z;
}

}  // namespace rfb
