// SprayCone: the conical spray zone of the paper (Fig. 1): apex, unit axis, height along the
// axis and half-angle. A particle is in the zone while its centre is inside the cone.
#pragma once

#include "Vector3.h"

namespace rfb {

class RotatingFrame;

class SprayCone {
public:
    // halfAngle in radians, 0 < halfAngle < pi/2; height > 0; axis need not be unit.
    SprayCone(const Vector3& apex, const Vector3& axis, double height, double halfAngle);

    const Vector3& apex() const { return apex_; }
    const Vector3& axis() const { return axis_; }
    double height() const { return height_; }
    double halfAngle() const { return halfAngle_; }
    double tanHalfAngle() const { return tanHalfAngle_; }

    bool contains(const Vector3& point) const;

    // A conservative test for "within `margin` of the cone" (the solid cone, apex to base):
    // true for every point at most `margin` away from it, and for some a little farther
    // (near the apex and the base rim), never false for a nearer one. fix spray/coating uses
    // it to list the particles that can enter the zone before its next full pass.
    bool withinDistance(const Vector3& point, double margin) const;

    // The largest distance of a point of the cone from the line through `origin` along
    // `unitAxis`: turning the cone by an angle a about that line moves none of its points by
    // more than a times this.
    double reachFromAxis(const Vector3& origin, const Vector3& unitAxis) const;

    // The same lab-fixed cone seen from a rotating frame that has turned by `angle`.
    SprayCone inFrame(const RotatingFrame& frame, double angle) const;

    // Two unit vectors completing `axis` to a right-handed orthonormal basis (e1, e2, axis).
    void basis(Vector3& e1, Vector3& e2) const;

private:
    Vector3 apex_, axis_;
    double height_, halfAngle_, tanHalfAngle_, cosHalfAngle_, sinHalfAngle_;
};

}  // namespace rfb
