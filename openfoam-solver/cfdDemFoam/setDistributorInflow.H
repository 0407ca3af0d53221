// Distributor inflow (couplingProperties/distributor, optional): gas enters through the
// cylindrical distributor at the superficial velocity u0, radially inward. Swirl `none`: no
// tangential velocity in the lab (the paper's slip wall); `vessel`: co-rotating with the
// distributor, at vesselOmega (default: the frame's omega; a lab-frame run must give it).
// In the rotating frame the lab velocity is seen minus omega x r. The patch
// voidage must be 1 (particle-free plenum), so interstitial = superficial there.
// rampTime T (s, optional): u0 grows linearly from 0 over T, as an operator opens the valve,
// instead of hitting the packed bed at once (a sudden start lifts the bed as a plug).
label distributorPatch = -1;
vectorField distributorInflow;
scalar distributorRamp = 0;
if (couplingProperties.found("distributor"))
{
    const dictionary& dist = couplingProperties.subDict("distributor");
    const word patchName(dist.get<word>("patch"));
    const label patchi = mesh.boundaryMesh().findPatchID(patchName);
    if (patchi < 0)
    {
        FatalIOErrorInFunction(dist) << "distributor patch " << patchName << " not in the mesh"
            << exit(FatalIOError);
    }
    const scalar u0 = dist.get<scalar>("superficialVelocity");
    if (!(u0 > 0))
    {
        FatalIOErrorInFunction(dist) << "superficialVelocity " << u0 << " must be > 0 (m/s, radially inward)"
            << exit(FatalIOError);
    }
    vector axis(dist.get<vector>("axis"));
    if (mag(axis) < SMALL)
    {
        FatalIOErrorInFunction(dist) << "axis " << axis << " has zero length" << exit(FatalIOError);
    }
    axis /= mag(axis);
    const point axisOrigin(dist.lookupOrDefault<point>("origin", Zero));
    const word swirl(dist.lookupOrDefault<word>("swirl", "none"));
    if (swirl != "none" && swirl != "vessel")
    {
        FatalIOErrorInFunction(dist) << "swirl " << swirl << " is unknown; valid: none vessel"
            << exit(FatalIOError);
    }
    const vector vesselOmega(dist.lookupOrDefault<vector>("vesselOmega", omega.value()));
    if (swirl == "vessel" && mag(vesselOmega) == 0)
    {
        FatalIOErrorInFunction(dist) << "swirl vessel needs the vessel's rate: give vesselOmega "
            "(rad/s) in the lab frame, where frame/omega is 0" << exit(FatalIOError);
    }
    if (!isA<fixedValueFvPatchVectorField>(U.boundaryField()[patchi]))
    {
        FatalIOErrorInFunction(dist) << "U on the distributor patch " << patchName
            << " must be fixedValue (the solver sets its values)" << exit(FatalIOError);
    }
    const vectorField& Cf = mesh.Cf().boundaryField()[patchi];
    vectorField inflow(Cf.size());
    forAll(Cf, facei)
    {
        vector r(Cf[facei] - axisOrigin);
        r -= axis*(axis & r);
        vector lab(-u0*r/mag(r));
        if (swirl == "vessel") lab += (vesselOmega ^ r);
        inflow[facei] = lab - (omega.value() ^ r);  // frame velocity (omega 0: lab)
    }
    distributorPatch = patchi;
    distributorInflow = inflow;
    distributorRamp = dist.lookupOrDefault<scalar>("rampTime", 0);
    if (distributorRamp < 0)
    {
        FatalIOErrorInFunction(dist) << "rampTime must be >= 0" << exit(FatalIOError);
    }
    const scalar share = distributorRamp > 0 ? min(runTime.value()/distributorRamp, 1.0) : 1.0;
    U.boundaryFieldRef()[patchi] == share*inflow;
    Info<< "cfdDemFoam: distributor " << patchName << ": u0 = " << u0 << " m/s inward, swirl " << swirl
        << (rotating ? ", seen from the rotating frame" : "")
        << ", ramped over " << distributorRamp << " s" << endl;
}
