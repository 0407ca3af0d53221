#include "SprayShadow.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rfb {

SprayShadow::SprayShadow(const SprayCone& cone, int requestedRays)
{
    if (requestedRays < 1) throw std::invalid_argument("number of rays must be >= 1");
    // Nodes of spacing h inside the unit disk: about pi / h^2 of them.
    spacing_ = std::sqrt(M_PI / requestedRays);
    gridHalfWidth_ = static_cast<int>(std::floor(1.0 / spacing_));
    const int width = 2 * gridHalfWidth_ + 1;
    rayOfNode_.assign(static_cast<size_t>(width) * width, -1);
    Vector3 e1, e2;
    cone.basis(e1, e2);
    for (int j = -gridHalfWidth_; j <= gridHalfWidth_; ++j)
        for (int i = -gridHalfWidth_; i <= gridHalfWidth_; ++i) {
            const double a = i * spacing_, b = j * spacing_;
            if (a * a + b * b > 1.0) continue;
            rayOfNode_[(j + gridHalfWidth_) * width + (i + gridHalfWidth_)] = rayCount();
            nodeA_.push_back(a);
            nodeB_.push_back(b);
            Vector3 u = cone.axis() + (e1 * a + e2 * b) * cone.tanHalfAngle();
            rays_.push_back(u / norm(u));
        }
}

std::vector<SprayShadow::Hit> SprayShadow::firstHits(const SprayCone& cone,
                                                     const std::vector<Vector3>& centres,
                                                     const std::vector<double>& radii) const
{
    std::vector<Hit> hits(rays_.size());
    Vector3 e1, e2;
    cone.basis(e1, e2);
    const double tanA = cone.tanHalfAngle();
    const int width = 2 * gridHalfWidth_ + 1;
    for (size_t p = 0; p < centres.size(); ++p) {
        const Vector3 c = centres[p] - cone.apex();
        const double r = radii[p];
        const double along = dot(c, cone.axis());
        if (along + r <= 0.0) continue;  // behind the apex
        const double a0 = dot(c, e1), b0 = dot(c, e2);
        int iLo = -gridHalfWidth_, iHi = gridHalfWidth_, jLo = iLo, jHi = iHi;
        if (along > r) {
            // Every point of the sphere projects, on the plane at unit axial distance,
            // within r (1 + |c_perp| / along) / (along - r) of the centre's projection.
            const double perp = std::sqrt(a0 * a0 + b0 * b0);
            const double bound = r * (1.0 + perp / along) / (along - r) / tanA;
            const double ac = a0 / (along * tanA), bc = b0 / (along * tanA);
            iLo = std::max(iLo, static_cast<int>(std::floor((ac - bound) / spacing_)));
            iHi = std::min(iHi, static_cast<int>(std::ceil((ac + bound) / spacing_)));
            jLo = std::max(jLo, static_cast<int>(std::floor((bc - bound) / spacing_)));
            jHi = std::min(jHi, static_cast<int>(std::ceil((bc + bound) / spacing_)));
        }
        const double cc = dot(c, c) - r * r;
        for (int j = jLo; j <= jHi; ++j)
            for (int i = iLo; i <= iHi; ++i) {
                const int ray = rayOfNode_[(j + gridHalfWidth_) * width + (i + gridHalfWidth_)];
                if (ray < 0) continue;
                Vector3 u = cone.axis() + (e1 * nodeA_[ray] + e2 * nodeB_[ray]) * tanA;
                u = u / norm(u);
                const double uc = dot(u, c);
                const double discriminant = uc * uc - cc;
                if (discriminant < 0.0) continue;
                double t = uc - std::sqrt(discriminant);
                if (t < 0.0) t = 0.0;  // apex inside the sphere: hit at once
                if (uc + std::sqrt(discriminant) < 0.0) continue;
                Hit& hit = hits[ray];
                if (t < hit.distance || (t == hit.distance && static_cast<int>(p) < hit.particle)) {
                    hit.distance = t;
                    hit.particle = static_cast<int>(p);
                }
            }
    }
    return hits;
}

}  // namespace rfb
