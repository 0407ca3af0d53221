// Pressure: continuity d(eps)/dt + div(eps U) = 0 with U = HbyA - rAU (eps | 1) grad p.
//
// The face flux (Rhie-Chow) made a steady state depend on the time step: the frozen packed
// annulus gave 0.911 of Ergun at dt 1.5e-4 s and 1.020 at 1.5e-5 s
// (docs/verification-coupling.md#the-packed-annulus-depended-on-the-gas-time-step).
// eps rAU = eps/(eps/dt + Ksl + ...) is a conductance, and the drag Ksl jumps between cells with
// the voidage. Interpolated linearly it is a mean of conductances, which lets too much gas
// through a face between a packed and a looser cell once Ksl outweighs eps/dt (large dt). Its
// face value is fvSchemes' interpolate(rAU), which the cases set to harmonic (the resistances of
// the two half cells in series): 0.978 / 0.967 / 1.025 at dt 1.5e-4 / 1e-4 / 1.5e-5 s. Giving the
// flux of H the same face conductance, (eps rAU)_f [flux(H/eps) + ddtCorr], took the spread down
// to 1.3 % (1.086 / 1.072 / 1.072) but put a 3 % pressure error into the gas-only sink + free
// vortex near the outlet, where the convection makes rAU vary (tests/tools/gas_frame_swirl.py), so it
// is not used.
volScalarField rAU(1.0/UEqn.A());
const volScalarField epsRAU(voidage*rAU);
const surfaceScalarField epsRAUf(fvc::interpolate(epsRAU, "interpolate(rAU)"));
surfaceScalarField rAUf("rAUf", modelA ? epsRAUf : surfaceScalarField(fvc::interpolate(rAU, "interpolate(rAU)")));
volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
// The time derivative is d(eps U)/dt: its flux correction carries eps rAU in both models.
surfaceScalarField phiHbyA
(
    "phiHbyA",
    fvc::flux(HbyA) + epsRAUf*fvc::ddtCorr(U, phi)
);

if (p.needReference())
{
    adjustPhi(phiHbyA, U, p);
}

constrainPressure(p, U, phiHbyA, rAUf);

while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(voidagef*rAUf, p)
     ==
        fvc::ddt(voidage) + fvc::div(voidagef*phiHbyA)
    );

    pEqn.setReference(pRefCell, pRefValue);
    pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux()/voidagef;
    }
}

phiEps = voidagef*phi;

p.relax();

U = HbyA - rAU*(modelA ? voidage*fvc::grad(p) : fvc::grad(p));
U.correctBoundaryConditions();

{
    // continuity error of the averaged equation
    const volScalarField contErr(fvc::ddt(voidage) + fvc::div(phiEps));
    const scalar sumLocalContErr = runTime.deltaTValue()*mag(contErr)().weightedAverage(mesh.V()).value();
    Info<< "continuity error: sum local = " << sumLocalContErr << endl;
}
