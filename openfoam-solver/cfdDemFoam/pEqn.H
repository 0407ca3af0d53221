// Pressure: continuity d(eps)/dt + div(eps U) = 0 with U = HbyA - rAU (eps | 1) grad p.
volScalarField rAU(1.0/UEqn.A());
surfaceScalarField rAUf("rAUf", modelA ? fvc::interpolate(voidage*rAU) : fvc::interpolate(rAU));
volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
// The time derivative is d(eps U)/dt: its flux correction carries eps rAU in both models.
surfaceScalarField phiHbyA
(
    "phiHbyA",
    fvc::flux(HbyA) + fvc::interpolate(voidage*rAU)*fvc::ddtCorr(U, phi)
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
