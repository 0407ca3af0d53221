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

void particleVolumeParts(const StructuredGrid& grid, VoidageMethod method, const Vector3& centre, double radius,
                         std::vector<VolumePart>& out)
{
    out.clear();
    const double volume = 4.0 / 3.0 * M_PI * radius * radius * radius;
    if (method == VoidageMethod::Centre) {
        out.push_back({grid.locate(centre), volume});
        return;
    }
    const auto& parts = dividedSphereCentroids();
    const double partVolume = volume / static_cast<double>(parts.size());
    for (const Vector3& offset : parts) out.push_back({grid.locate(centre + offset * radius), partVolume});
}

void depositSolidVolume(const StructuredGrid& grid, VoidageMethod method,
                        const std::vector<Vector3>& centres, const std::vector<double>& radii,
                        SolidVolumeTally& tally)
{
    if (tally.solidVolume.empty()) tally.solidVolume.assign(grid.cellCount(), 0.0);
    std::vector<VolumePart> parts;
    for (size_t p = 0; p < centres.size(); ++p) {
        particleVolumeParts(grid, method, centres[p], radii[p], parts);
        for (const VolumePart& part : parts) {
            if (part.cell < 0) {
                tally.outsideVolume += part.volume;
                ++tally.outsideParts;
            } else {
                tally.solidVolume[part.cell] += part.volume;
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
