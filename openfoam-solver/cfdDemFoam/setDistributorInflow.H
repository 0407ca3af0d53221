// Distributor inflow (couplingProperties/distributor, optional): gas enters through the
// distributor at the superficial velocity u0: radially inward through a cylindrical one (`axis`,
// the RFB's), or along `direction` through a flat one (the FB's plate). Swirl `none`: no
// tangential velocity in the lab; `vessel`: co-rotating with the distributor, at vesselOmega
// (default: the frame's omega; a lab-frame run must give it); `slip` (the paper's slip wall):
// the tangential velocity relative to the turning wall continued from the next cell.
// In the rotating frame the lab velocity is seen minus omega x r.
// The inflow is set interstitial, u0/eps_face, every step after the voidage update, so that the
// gas volume flux is u0 A whatever the patch's voidage says lies behind the distributor: 1 for a
// particle-free plenum (fixedValue 1, or zeroGradient over plenum rows), the bed's own where it
// touches the inlet face (zeroGradient: the RFB, whose distributor is the DEM wall). A face
// voidage of 1 next to a packed cell, with the pressure condition extrapolating the face gradient
// from that cell (fixedFluxExtrapolatedPressure), gives the face the gradient of an empty cell
// (eps^2 smaller), and the first cell row, where the bed sits, lost about half of its Gauss
// pressure gradient: its particles got 0.43-0.60 of their weight (docs/design.md#bag-filter-and-distributor).
// rampTime T (s, optional): u0 grows linearly from 0 over T, as an operator opens the valve,
// instead of hitting the packed bed at once (a sudden start lifts the bed as a plug).
label distributorPatch = -1;
vectorField distributorSuperficial;  // u0 along the inflow: divided by the face voidage each step
vectorField distributorCarried;      // swirl and -omega x r: the same at any voidage
bool distributorSlip = false;        // swirl slip: the tangential velocity of the cell next to the face
vector distributorWallOmega(Zero);   // swirl slip: the vessel's rate in the solved frame (0 in the rotating one)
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
        FatalIOErrorInFunction(dist) << "superficialVelocity " << u0 << " must be > 0 (m/s, into the domain)"
            << exit(FatalIOError);
    }
    // `direction D`: a flat distributor, the gas enters along D (the FB's plate); else `axis A`:
    // a cylindrical one, radially inward about the axis A through `origin` (the RFB's)
    const bool flat = dist.found("direction");
    vector axis(flat ? dist.get<vector>("direction") : dist.get<vector>("axis"));
    if (mag(axis) < SMALL)
    {
        FatalIOErrorInFunction(dist) << (flat ? "direction " : "axis ") << axis << " has zero length"
            << exit(FatalIOError);
    }
    axis /= mag(axis);
    const point axisOrigin(dist.lookupOrDefault<point>("origin", Zero));
    const word swirl(dist.lookupOrDefault<word>("swirl", "none"));
    if (swirl != "none" && swirl != "vessel" && swirl != "slip")
    {
        FatalIOErrorInFunction(dist) << "swirl " << swirl << " is unknown; valid: none vessel slip"
            << exit(FatalIOError);
    }
    distributorSlip = swirl == "slip";
    const vector vesselOmega(dist.lookupOrDefault<vector>("vesselOmega", omega.value()));
    distributorWallOmega = vesselOmega - omega.value();
    if ((swirl == "vessel" || swirl == "slip") && mag(vesselOmega) == 0)
    {
        FatalIOErrorInFunction(dist) << "swirl " << swirl << " needs the vessel's rate: give vesselOmega "
            "(rad/s) in the lab frame, where frame/omega is 0" << exit(FatalIOError);
    }
    if (!isA<fixedValueFvPatchVectorField>(U.boundaryField()[patchi]))
    {
        FatalIOErrorInFunction(dist) << "U on the distributor patch " << patchName
            << " must be fixedValue (the solver sets its values)" << exit(FatalIOError);
    }
    const vectorField& Cf = mesh.Cf().boundaryField()[patchi];
    distributorSuperficial.setSize(Cf.size());
    distributorCarried.setSize(Cf.size());
    forAll(Cf, facei)
    {
        vector r(Cf[facei] - axisOrigin);
        r -= axis*(axis & r);
        distributorSuperficial[facei] = flat ? u0*axis : -u0*r/mag(r);
        vector carried(Zero);
        if (swirl == "vessel") carried += (vesselOmega ^ r);
        distributorCarried[facei] = carried - (omega.value() ^ r);  // frame velocity (omega 0: lab)
    }
    distributorPatch = patchi;
    distributorRamp = dist.lookupOrDefault<scalar>("rampTime", 0);
    if (distributorRamp < 0)
    {
        FatalIOErrorInFunction(dist) << "rampTime must be >= 0" << exit(FatalIOError);
    }
    const word voidageType(voidage.boundaryField()[patchi].type());
    Info<< "cfdDemFoam: distributor " << patchName << ": u0 = " << u0 << " m/s ";
    if (flat) Info<< "along " << axis; else Info<< "radially inward";
    Info<< ", swirl " << swirl
        << (rotating ? ", seen from the rotating frame" : "")
        << ", ramped over " << distributorRamp << " s, face voidage " << voidageType << endl;
}

// The distributor's inflow at time t for the current face voidage (call after the voidage update).
auto setDistributorInflow = [&]()
{
    if (distributorPatch < 0) return;
    const scalar share = distributorRamp > 0 ? min(runTime.value()/distributorRamp, 1.0) : 1.0;
    const scalarField& faceVoidage = voidage.boundaryField()[distributorPatch];
    if (gMin(faceVoidage) <= 0)
    {
        FatalErrorInFunction
            << "voidage <= 0 on the distributor patch " << mesh.boundary()[distributorPatch].name()
            << " at time " << runTime.timeName() << ": the inflow u0/eps is undefined" << exit(FatalError);
    }
    if (distributorSlip)
    {
        // a slip wall turning with the vessel: the gas's tangential velocity relative to the wall
        // is continued from the cell next to the face, u_face = u_cell + w x (r_face - r_cell)
        // with w the wall's rate in the solved frame (0 in the rotating frame), so that both
        // frames see the same condition (copying u_cell in either frame made them differ by
        // w x (r_face - r_cell), 2 % of the wall speed: docs/design.md#bag-filter-and-distributor)
        const fvPatch& patch = mesh.boundary()[distributorPatch];
        const vectorField slip
        (
            U.boundaryField()[distributorPatch].patchInternalField()
          + (distributorWallOmega ^ (patch.Cf() - patch.Cn()))
        );
        const vectorField n(patch.nf());
        U.boundaryFieldRef()[distributorPatch] ==
            share*distributorSuperficial/faceVoidage + (slip - n*(n & slip));
        return;
    }
    U.boundaryFieldRef()[distributorPatch] ==
        share*(distributorSuperficial/faceVoidage + distributorCarried);
};
setDistributorInflow();
