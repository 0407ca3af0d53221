// Gas Courant number of this CFD step, Co = 0.5 max over cells of (sum over faces |phi|) / V dt
// (the measure of OpenFOAM's CourantNo.H), phi being the interstitial gas flux. The time step
// is the DEM's (demTimeStep x demStepsPerCfdStep), not chosen for the gas: where the gas moves
// more than a cell per step the PIMPLE solution loses accuracy long before it diverges, so the
// run warns once (naming the cell and what to change) and the progress line reports the largest
// value since the line before. The cost: one face sum per step, against a pressure solve.
{
    const scalarField sumPhi(fvc::surfaceSum(mag(phi))().primitiveField());
    const scalarField Co(0.5*sumPhi/mesh.V().field()*runTime.deltaTValue());
    const label worst = Co.size() ? findMax(Co) : -1;
    const scalar localCo = worst >= 0 ? Co[worst] : 0;
    const scalar CoNum = returnReduce(localCo, maxOp<scalar>());
    largestCourant = max(largestCourant, CoNum);
    if (CoNum > maxCourant && !warnedCourant)
    {
        warnedCourant = true;
        if (worst >= 0 && localCo == CoNum)
        {
            Pout<< "cfdDemFoam: the largest gas Courant number is in the cell at " << mesh.C()[worst] << endl;
        }
        Warning
            << "the gas Courant number is " << CoNum << " at time " << runTime.timeName()
            << " (cell named above), above progress/maxCo " << maxCourant << " in constant/couplingProperties"
            << " (reported once): the gas crosses more than that share of a cell per CFD step, which PIMPLE"
            << " resolves with less accuracy. Shorten the CFD step (liggghtsCoeffs/demStepsPerCfdStep or"
            << " demTimeStep) or use coarser cells" << endl;
    }
}
