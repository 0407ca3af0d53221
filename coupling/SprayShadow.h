// SprayShadow: droplets travel on straight rays from the cone apex; a ray deposits its mass
// on the first particle it meets, so particles hidden behind others stay dry.
//
// Rays: one per node of a square grid laid over the cone's cross-section (uniform areal
// density at every distance from the apex, a full-cone nozzle). For each particle only the
// rays inside a conservative bound of its shadow are tested exactly, so the cost is
// O(particles in the zone x rays per particle), not O(particles x rays).
#pragma once

#include <limits>
#include <vector>

#include "SprayCone.h"

namespace rfb {

class SprayShadow {
public:
    SprayShadow(const SprayCone& cone, int requestedRays);

    int rayCount() const { return static_cast<int>(rays_.size()); }
    const Vector3& ray(int i) const { return rays_[i]; }  // unit direction in the cone it was built for

    struct Hit {
        double distance = std::numeric_limits<double>::infinity();  // from the apex
        int particle = -1;                                          // index in the input
    };

    // First particle hit by each ray of `cone` (same axis grid as the constructor's cone,
    // possibly moved/turned). Particles given by centre and radius.
    std::vector<Hit> firstHits(const SprayCone& cone, const std::vector<Vector3>& centres,
                               const std::vector<double>& radii) const;

private:
    int gridHalfWidth_;  // grid nodes run from -gridHalfWidth_ to +gridHalfWidth_
    double spacing_;     // node spacing in units of the cross-section radius
    std::vector<int> rayOfNode_;  // -1 outside the cross-section
    std::vector<double> nodeA_, nodeB_;  // normalised cross-section coordinates of each ray
    std::vector<Vector3> rays_;
};

}  // namespace rfb
