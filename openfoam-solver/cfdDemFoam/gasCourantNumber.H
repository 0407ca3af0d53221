// The gas Courant number of this CFD step (GasCourantNumber.H). The time step is the DEM's
// (demTimeStep x demStepsPerCfdStep), not chosen for the gas: where the gas crosses more than a
// cell per step PIMPLE loses accuracy long before it diverges, so the run warns once (naming the
// cell and what to change), and the progress line reports the largest value since the line before.
{
    const GasCourant Co = gasCourantNumber(mesh, phi, runTime.deltaTValue());
    largestCourant = max(largestCourant, Co.value);
    particles.recordGasCourant(Co.value);
    if (Co.value > maxCourant && !warnedCourant)
    {
        warnedCourant = true;
        if (Co.cell >= 0)
        {
            Pout<< "cfdDemFoam: the largest gas Courant number is in the cell at " << mesh.C()[Co.cell] << endl;
        }
        Warning
            << "the gas Courant number is " << Co.value << " at time " << runTime.timeName()
            << " (cell named above), above progress/maxCo " << maxCourant << " in constant/couplingProperties"
            << " (reported once): the gas crosses more than that share of a cell per CFD step, which PIMPLE"
            << " resolves with less accuracy. Shorten the CFD step (liggghtsCoeffs/demStepsPerCfdStep or"
            << " demTimeStep) or use coarser cells" << endl;
    }
}
