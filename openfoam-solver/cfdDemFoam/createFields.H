Info<< "Reading transportProperties\n" << endl;
IOdictionary transportProperties
(
    IOobject("transportProperties", runTime.constant(), mesh, IOobject::MUST_READ, IOobject::NO_WRITE)
);
// kinematic viscosity and density of the gas (air: 1.5e-5 m2/s, 1.205 kg/m3)
const dimensionedScalar nu("nu", dimViscosity, transportProperties);
const dimensionedScalar rho("rho", dimDensity, transportProperties);

Info<< "Reading couplingProperties\n" << endl;
IOdictionary couplingProperties
(
    IOobject("couplingProperties", runTime.constant(), mesh, IOobject::MUST_READ, IOobject::NO_WRITE)
);
// model A (paper eqs. 2-4: eps grad p in the gas) or model B (grad p in the gas)
const word model(couplingProperties.get<word>("model"));
if (model != "A" && model != "B")
{
    FatalIOErrorInFunction(couplingProperties)
        << "model " << model << " is unknown; valid: A B" << exit(FatalIOError);
}
const bool modelA = (model == "A");
// false: the paper's inviscid limit
const bool viscous = couplingProperties.lookupOrDefault<bool>("viscous", true);
// Frame rotating at omega about origin: Coriolis and centrifugal terms in the gas (SRF form)
const dictionary frameDict(couplingProperties.subOrEmptyDict("frame"));
const dimensionedVector omega("omega", dimless/dimTime, frameDict.lookupOrDefault<vector>("omega", Zero));
const dimensionedVector frameOrigin("origin", dimLength, frameDict.lookupOrDefault<vector>("origin", Zero));
const bool rotating = mag(omega.value()) > 0;

Info<< "Reading field p (kinematic, P/rho)\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U (interstitial gas velocity)\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field voidage\n" << endl;
volScalarField voidage
(
    IOobject("voidage", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

// implicit drag coefficient sum K_j / (rho V), 1/s, and the K-weighted particle velocity
volScalarField Ksl
(
    IOobject("Ksl", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar("Ksl", dimless/dimTime, 0),
    zeroGradientFvPatchScalarField::typeName
);
volVectorField Us
(
    IOobject("Us", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedVector("Us", dimVelocity, Zero),
    zeroGradientFvPatchVectorField::typeName
);

// phi: interstitial flux U_f.S; phiEps: gas volume flux eps_f U_f.S (the conserved one)
surfaceScalarField phi
(
    IOobject("phi", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    fvc::flux(U)
);
surfaceScalarField voidagef("voidagef", fvc::interpolate(voidage));
surfaceScalarField phiEps("phiEps", voidagef*phi);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

// position relative to the frame origin, for the centrifugal term
const volVectorField frameRadius("frameRadius", mesh.C() - frameOrigin);

CfdDemCoupling particles(mesh, couplingProperties, rho.value(), nu.value(), modelA);

const dictionary progressDict(couplingProperties.subOrEmptyDict("progress"));
const scalar progressInterval = progressDict.lookupOrDefault<scalar>("interval", 0.01);
const word pressureDropFrom(progressDict.lookupOrDefault<word>("pressureDropFrom", "inlet"));
const word pressureDropTo(progressDict.lookupOrDefault<word>("pressureDropTo", "outlet"));
// warn once when the gas Courant number of a CFD step exceeds this (gasCourantNumber.H)
const scalar maxCourant = progressDict.lookupOrDefault<scalar>("maxCo", 1.0);
if (!(maxCourant > 0))
{
    FatalIOErrorInFunction(progressDict)
        << "progress/maxCo must be > 0 (the gas Courant number above which the run warns), got "
        << maxCourant << exit(FatalIOError);
}
