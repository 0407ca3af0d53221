#include "Voidage.h"

#include <cmath>

namespace rfb {

const std::vector<Vector3>& dividedSphereCentroids()
{
    static const std::vector<Vector3> centroids = [] {
        std::vector<Vector3> c;
        // Shell boundaries of equal volume: r_k = (k / 3)^(1/3).
        for (int shell = 0; shell < 3; ++shell) {
            const double a = std::cbrt(shell / 3.0), b = std::cbrt((shell + 1) / 3.0);
            // Centroid of one octant of the shell: every coordinate 3/8 (b^4 - a^4) / (b^3 - a^3).
            const double s = 3.0 / 8.0 * (b * b * b * b - a * a * a * a) / (b * b * b - a * a * a);
            for (int octant = 0; octant < 8; ++octant)
                c.push_back({(octant & 1) ? s : -s, (octant & 2) ? s : -s, (octant & 4) ? s : -s});
        }
        return c;
    }();
    return centroids;
}

void depositSolidVolume(const StructuredGrid& grid, VoidageMethod method,
                        const std::vector<Vector3>& centres, const std::vector<double>& radii,
                        SolidVolumeTally& tally)
{
    if (tally.solidVolume.empty()) tally.solidVolume.assign(grid.cellCount(), 0.0);
    for (size_t p = 0; p < centres.size(); ++p) {
        const double volume = 4.0 / 3.0 * M_PI * radii[p] * radii[p] * radii[p];
        if (method == VoidageMethod::Centre) {
            const int cell = grid.locate(centres[p]);
            if (cell < 0) {
                tally.outsideVolume += volume;
                ++tally.outsideParts;
            } else {
                tally.solidVolume[cell] += volume;
            }
            continue;
        }
        const auto& parts = dividedSphereCentroids();
        const double partVolume = volume / static_cast<double>(parts.size());
        for (const Vector3& offset : parts) {
            const int cell = grid.locate(centres[p] + offset * radii[p]);
            if (cell < 0) {
                tally.outsideVolume += partVolume;
                ++tally.outsideParts;
            } else {
                tally.solidVolume[cell] += partVolume;
            }
        }
    }
}

VoidageField voidageFromSolid(const StructuredGrid& grid, const std::vector<double>& solidVolume,
                              double minimumVoidage)
{
    VoidageField field;
    field.voidage.resize(solidVolume.size());
    for (size_t c = 0; c < solidVolume.size(); ++c) {
        double eps = 1.0 - solidVolume[c] / grid.cellVolume(static_cast<int>(c));
        if (minimumVoidage > 0.0 && eps < minimumVoidage) {
            eps = minimumVoidage;
            ++field.boundedCells;
        }
        field.voidage[c] = eps;
    }
    return field;
}

}  // namespace rfb
