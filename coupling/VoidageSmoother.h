// A grid-independent voidage: the particles' solid volume, deposited by the centre or the
// divided method (Voidage.h), spread over a length L by diffusion on the structured grid: the
// solid volume S_c of each cell evolves as dS_c/dtau = sum over its faces of A/d (S_n/V_n - S_c/V_c)
// for a pseudo-time tau = L^2 / 2 (a Gaussian of standard deviation L per direction on a fine
// grid), in explicit steps small enough that no cell's solid fraction leaves the range of its
// neighbours' (no negative voidage, no overfilled cell from the spreading itself).
//
// Why: the drag laws are steep in eps ((1-eps)^2/eps^3), so a cell that is half bed and half
// freeboard, or a fine cell that holds one particle centre or none, gives a drag that depends on
// the cell size (validation/README.md: the packed annulus 0.45-0.94 of Ergun). Spreading over a
// fixed physical length makes the field, and the drag, converge as the grid is refined.
//
// Exactly conservative: every face flux is added to one cell and subtracted from the other, so
// sum S_c is kept to round-off; walls and open boundaries carry no flux (the volume stays in the
// mesh), periodic axes pass it across. The solver applies it to the whole grid on every rank
// (the solid volume gathered first), so the result does not depend on the rank count.
#pragma once

#include <vector>

#include "StructuredGrid.h"

namespace rfb {

class VoidageSmoother {
public:
    // length L > 0 (m); periodic: as StructuredGrid::faces.
    VoidageSmoother(const StructuredGrid& grid, double length, const bool periodic[3]);

    // Spread the solid volume per cell (m3, the grid's cell order) in place.
    void smooth(std::vector<double>& solidVolume) const;

    int steps() const { return steps_; }

private:
    std::vector<GridFace> faces_;
    std::vector<double> volume_;
    double dtau_;
    int steps_;
};

}  // namespace rfb
