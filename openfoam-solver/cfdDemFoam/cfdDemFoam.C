/*---------------------------------------------------------------------------*\
Application
    cfdDemFoam

Description
    Locally averaged (Anderson & Jackson) incompressible gas with PIMPLE,
    coupled to LIGGGHTS hosted in the same process (or to frozen particles):
    the DEM-CFD model of Nakamura, Iwasaki & Watano (Chem. Pharm. Bull. 54(6)
    2006) for film coating in a rotating fluidized bed. Model A (the paper's
    eps grad p in the gas) or B; viscous or the paper's inviscid limit; drag
    implicit in the gas; optional rotating frame (Coriolis, centrifugal).

    Each time step: DEM steps -> voidage, drag coefficients -> gas PIMPLE ->
    forces on the particles.
\*---------------------------------------------------------------------------*/

#include <mpi.h>

#include <chrono>

#include "fvCFD.H"
#include "pimpleControl.H"
#include "CfdDemCoupling.H"
#include "SeriesFile.h"
#include "FloatingPointReport.H"
#include "GasCourantNumber.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "CFD-DEM: voidage-averaged gas coupled to LIGGGHTS (or frozen particles)"
    );

    #include "setRootCase.H"

    // LIGGGHTS and our router need MPI also in a serial run, where OpenFOAM leaves it off.
    int mpiUp = 0;
    MPI_Initialized(&mpiUp);
    const bool ownMpi = !mpiUp;
    if (ownMpi) MPI_Init(&argc, &argv);
    if (ownMpi)
    {
        int ranks = 1;
        MPI_Comm_size(MPI_COMM_WORLD, &ranks);
        if (ranks > 1)
        {
            // every rank would think it is alone: each would hold all particles and write the case
            FatalErrorInFunction << "started on " << ranks << " MPI ranks without -parallel: run "
                "mpirun -np " << ranks << " cfdDemFoam -parallel (after decomposePar)" << exit(FatalError);
        }
    }

    rfb::installFloatingPointReport();  // after OpenFOAM's trap (argList): says where it stopped

    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createFields.H"
    #include "setDistributorInflow.H"

    const scalar demDeltaT = particles.couplingTimeStep();
    if (demDeltaT > 0 && mag(runTime.deltaTValue() - demDeltaT) > 1e-9*demDeltaT)
    {
        Info<< "cfdDemFoam: CFD time step set to demTimeStep x demStepsPerCfdStep = " << demDeltaT
            << " s (controlDict has " << runTime.deltaTValue() << ")" << endl;
        runTime.setDeltaT(demDeltaT);
    }

    const auto wallStart = std::chrono::steady_clock::now();
    const scalar startTime = runTime.value();
    const scalar span = max(runTime.endTime().value() - startTime, SMALL);
    scalar nextProgress = startTime;

    const label fromPatch = mesh.boundaryMesh().findPatchID(pressureDropFrom);
    const label toPatch = mesh.boundaryMesh().findPatchID(pressureDropTo);
    autoPtr<OFstream> pressureFile;
    if (Pstream::master() && fromPatch >= 0 && toPatch >= 0)
    {
        mkDir(runTime.globalPath()/"postProcessing");
        const fileName file(runTime.globalPath()/"postProcessing"/"pressureDrop.dat");
        // A run continued from a written time appends to the series of the run that wrote it,
        // without the rows that run wrote after that time (this run writes them again).
        const bool continued = startTime > 0 && isFile(file);
        std::string reason;
        if (continued && !rfb::trimSeriesAfter(file, startTime + 0.5*runTime.deltaTValue(), reason))
        {
            FatalErrorInFunction << reason << exit(FatalError);
        }
        pressureFile.reset(new OFstream(file, IOstream::ASCII, IOstream::currentVersion, IOstream::UNCOMPRESSED, continued));
        if (!pressureFile().good())
        {
            FatalErrorInFunction << "cannot open " << file << " for writing" << exit(FatalError);
        }
        if (!continued)
        {
            pressureFile() << "# time  pressureDrop(Pa) " << pressureDropFrom << " - " << pressureDropTo << nl;
        }
    }

    scalar largestCourant = 0;  // since the last progress line (gasCourantNumber.H)
    bool warnedCourant = false;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        ++runTime;

        rfb::setFloatingPointContext("the DEM steps, the voidage or the drag coefficients", runTime.value(), runTime.timeIndex());
        particles.evolve(voidage, Ksl, Us, U);
        setDistributorInflow();  // u0/eps on the face: after the voidage update
        voidagef = fvc::interpolate(voidage);
        phiEps = voidagef*phi;

        rfb::setFloatingPointContext("the gas solve (momentum, pressure)", runTime.value(), runTime.timeIndex());
        while (pimple.loop())
        {
            #include "UEqn.H"

            while (pimple.correct())
            {
                #include "pEqn.H"
            }
        }

        #include "gasCourantNumber.H"

        rfb::setFloatingPointContext("the forces on the particles", runTime.value(), runTime.timeIndex());
        particles.applyForces(U, p);
        rfb::setFloatingPointContext("the outputs", runTime.value(), runTime.timeIndex());

        if (fromPatch >= 0 && toPatch >= 0)
        {
            const scalar pFrom = gSum(p.boundaryField()[fromPatch]*mesh.magSf().boundaryField()[fromPatch])
                /gSum(mesh.magSf().boundaryField()[fromPatch]);
            const scalar pTo = gSum(p.boundaryField()[toPatch]*mesh.magSf().boundaryField()[toPatch])
                /gSum(mesh.magSf().boundaryField()[toPatch]);
            if (pressureFile.valid())
            {
                // whole lines, flushed: a run that stops keeps every row written so far
                pressureFile() << runTime.value() << " " << rho.value()*(pFrom - pTo) << endl;
            }
        }

        runTime.write();
        particles.checkpoint();  // at a write time: the particles beside the fields

        // not runTime.run(): it would execute the function objects a second time this step
        const bool last = runTime.value() >= runTime.endTime().value() - 0.5*runTime.deltaTValue();
        if (runTime.value() >= nextProgress - 0.5*runTime.deltaTValue() || last)
        {
            nextProgress += progressInterval;
            const double wall =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
            const scalar done = min((runTime.value() - startTime)/span, 1.0);
            const double dem = particles.demSeconds(), coupling = particles.couplingSeconds();
            const double cfd = max(wall - dem - coupling, 0.0);
            Info<< "progress: t = " << runTime.value() << " s (" << 100*done << " %), wall " << wall
                << " s, ETA " << (done > 0 ? wall*(1 - done)/done : 0) << " s; DEM "
                << 100*dem/max(wall, SMALL) << " %, CFD " << 100*cfd/max(wall, SMALL) << " %, coupling "
                << 100*coupling/max(wall, SMALL) << " %; ";
            particles.report(Info, voidage);
            Info<< ", gas Courant number " << largestCourant;
            largestCourant = 0;
            if (distributorPatch >= 0)
            {
                // the gas volume that entered this step against the distributor's u0 A: 1 whatever
                // the face voidage (the inflow is u0/eps_face), a check on the inlet condition
                const scalar target = -gSum(distributorSuperficial & mesh.Sf().boundaryField()[distributorPatch]);
                const scalar share = distributorRamp > 0 ? min(runTime.value()/distributorRamp, 1.0) : 1.0;
                Info<< ", distributor inflow / (u0 A) "
                    << -gSum(phiEps.boundaryField()[distributorPatch])/max(share*target, VSMALL);
            }
            Info<< endl;
        }
    }

    particles.finish();
    particles.close();  // LIGGGHTS goes before MPI_Finalize below

    // OpenFOAM's usual closing figures: this process's CPU time (the master's on several ranks)
    // and the wall time; validation/work_precision.py takes the run's cost from them
    Info<< "ExecutionTime = " << runTime.elapsedCpuTime() << " s  ClockTime = " << runTime.elapsedClockTime()
        << " s\n" << endl;
    Info<< "End\n" << endl;

    if (ownMpi) MPI_Finalize();
    return 0;
}
