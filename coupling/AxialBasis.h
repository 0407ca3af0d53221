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

#include "Vector3.h"

namespace rfb {

class AxialBasis {
public:
    // The basis at `point` about the line through `origin` along `axis` (any length > 0).
    // On the axis itself (radial distance below 1e-12 of |point - origin| + 1) the radial
    // direction is undefined: a fixed perpendicular of the axis is taken, the same every time,
    // so that a particle that stays there keeps its force.
    AxialBasis(const Vector3& axis, const Vector3& origin, const Vector3& point);

    const Vector3& radial() const { return radial_; }          // e_r, unit, perpendicular to the axis
    const Vector3& tangential() const { return tangential_; }  // e_t = e_a x e_r
    const Vector3& axial() const { return axial_; }            // e_a, unit

    // (v . e_r, v . e_t, v . e_a)
    Vector3 components(const Vector3& v) const;
    // c.x e_r + c.y e_t + c.z e_a
    Vector3 vector(const Vector3& c) const;

private:
    Vector3 radial_, tangential_, axial_;
};

}  // namespace rfb
