/*---------------------------------------------------------------------------*\
Description
    The gas Courant number of a CFD step, Co = 0.5 max over cells of
    (sum over faces |phi|) / V dt: the measure of OpenFOAM's CourantNo.H, with
    phi the interstitial gas flux. Its own translation unit, so that its cost
    per step is one line of a profile (validation/guard_overhead.py).
\*---------------------------------------------------------------------------*/
#ifndef GasCourantNumber_H
#define GasCourantNumber_H

#include "fvMesh.H"
#include "surfaceFields.H"

namespace Foam
{

struct GasCourant
{
    scalar value;   // the largest on any rank
    label cell;     // on this rank: the cell that holds it, -1 when another rank does
};

GasCourant gasCourantNumber(const fvMesh& mesh, const surfaceScalarField& phi, scalar deltaT);

} // namespace Foam

#endif
