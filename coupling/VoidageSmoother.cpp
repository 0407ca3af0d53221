#include "VoidageSmoother.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rfb {

VoidageSmoother::VoidageSmoother(const StructuredGrid& grid, double length, const bool periodic[3])
    : faces_(grid.faces(periodic)), dtau_(0), steps_(0)
{
    if (!(length > 0)) throw std::invalid_argument("smoothing length must be > 0, got " + std::to_string(length));
    volume_.resize(grid.cellCount());
    for (int c = 0; c < grid.cellCount(); ++c) volume_[c] = grid.cellVolume(c);
    // stable and bounded: dtau sum_f (A/d) / V_c <= 1/2 in every cell
    std::vector<double> sum(volume_.size(), 0.0);
    for (const GridFace& f : faces_) {
        sum[f.a] += f.areaOverDistance;
        sum[f.b] += f.areaOverDistance;
    }
    double limit = INFINITY;
    for (size_t c = 0; c < sum.size(); ++c)
        if (sum[c] > 0) limit = std::min(limit, 0.5 * volume_[c] / sum[c]);
    const double tau = 0.5 * length * length;
    if (std::isinf(limit)) return;  // one cell, or none joined: nothing to spread
    steps_ = static_cast<int>(std::ceil(tau / limit));
    dtau_ = tau / steps_;
}

void VoidageSmoother::smooth(std::vector<double>& solid) const
{
    if (solid.size() != volume_.size())
        throw std::invalid_argument("smooth: " + std::to_string(solid.size()) + " cells given, the grid has " +
                                    std::to_string(volume_.size()));
    std::vector<double> change(solid.size());
    for (int step = 0; step < steps_; ++step) {
        std::fill(change.begin(), change.end(), 0.0);
        for (const GridFace& f : faces_) {
            const double flux = dtau_ * f.areaOverDistance * (solid[f.b] / volume_[f.b] - solid[f.a] / volume_[f.a]);
            change[f.a] += flux;
            change[f.b] -= flux;
        }
        for (size_t c = 0; c < solid.size(); ++c) solid[c] += change[c];
    }
}

}  // namespace rfb
