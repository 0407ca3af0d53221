#include "GasCourantNumber.H"

#include "fvcSurfaceIntegrate.H"

Foam::GasCourant Foam::gasCourantNumber(const fvMesh& mesh, const surfaceScalarField& phi, const scalar deltaT)
{
    const scalarField sumPhi(fvc::surfaceSum(mag(phi))().primitiveField());
    const scalarField Co(0.5*sumPhi/mesh.V().field()*deltaT);
    const label worst = Co.size() ? findMax(Co) : -1;
    const scalar local = worst >= 0 ? Co[worst] : 0;
    const scalar largest = returnReduce(local, maxOp<scalar>());
    return {largest, worst >= 0 && local == largest ? worst : -1};
}
