// Gas momentum, locally averaged (Anderson & Jackson), per unit gas density:
//   d(eps U)/dt + div(phiEps U) - div(eps nu grad U) + Ksl U
//     = Ksl Us - eps (2 w x U + w x (w x r)) - (eps | 1) grad p          (model A | B)
// The drag is implicit: Ksl on the diagonal, Ksl Us on the right (paper eqs. 2-4, 13, 14).

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(voidage, U) + fvm::div(phiEps, U)
  + fvm::Sp(Ksl, U)
 ==
    Ksl*Us
);
fvVectorMatrix& UEqn = tUEqn.ref();

if (viscous)
{
    UEqn -= fvm::laplacian(voidage*nu, U);
}

if (rotating)
{
    // Frame terms (SRF form): Coriolis explicit, centrifugal as a source
    UEqn += voidage*(2.0*(omega ^ U) + (omega ^ (omega ^ frameRadius)));
}

UEqn.relax();

if (pimple.momentumPredictor())
{
    if (modelA)
    {
        solve(UEqn == -voidage*fvc::grad(p));
    }
    else
    {
        solve(UEqn == -fvc::grad(p));
    }
}
