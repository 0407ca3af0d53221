// Voidage: the gas volume fraction of each cell from the particles in it.
//
// centre  (the paper's): a particle's whole volume goes to the cell that holds its centre.
// divided (smooth): the sphere is cut into 3 equal-volume shells x 8 octants; each of the 24
//         equal parts goes to the cell that holds its centroid. Exact first moment, and the
//         parts sum to the sphere's volume by construction.
// Either way sum over cells of (1 - eps) dV + volume outside the mesh = sum of particle volumes
// to round-off; a lower bound on eps, when it bites, is counted, never silent.
#pragma once

#include <vector>

#include "StructuredGrid.h"

namespace rfb {

enum class VoidageMethod { Centre, Divided };

struct SolidVolumeTally {
    std::vector<double> solidVolume;  // per cell, m3
    double outsideVolume = 0.0;       // particle volume that fell outside the mesh, m3
    long outsideParts = 0;            // particles (centre) or parts (divided) outside
};

// One piece of a particle's volume and the cell it goes to (-1: outside the grid).
struct VolumePart {
    int cell;
    double volume;  // m3
};

// The pieces of one particle's volume by `method` (replacing `out`'s contents): centre, the whole
// sphere in the cell of its centre; divided, its 24 equal parts in the cells of their centroids.
// The one kernel of both: depositSolidVolume and cfdDemFoam (which routes the pieces to the rank
// owning their cell) call it.
void particleVolumeParts(const StructuredGrid& grid, VoidageMethod method, const Vector3& centre, double radius,
                         std::vector<VolumePart>& out);

// Adds the particles' volume into `tally` (sized to grid.cellCount() on first use).
void depositSolidVolume(const StructuredGrid& grid, VoidageMethod method,
                        const std::vector<Vector3>& centres, const std::vector<double>& radii,
                        SolidVolumeTally& tally);

// Offsets of the 24 part centroids of a unit sphere (radius 1); each part is 1/24 of it.
const std::vector<Vector3>& dividedSphereCentroids();

struct VoidageField {
    std::vector<double> voidage;
    long boundedCells = 0;  // cells where the lower bound replaced a smaller value
};

// eps = 1 - solid / dV per cell, then max(eps, minimumVoidage) (0 disables the bound).
VoidageField voidageFromSolid(const StructuredGrid& grid, const std::vector<double>& solidVolume,
                              double minimumVoidage);

}  // namespace rfb
