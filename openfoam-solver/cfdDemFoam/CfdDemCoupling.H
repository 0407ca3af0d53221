/*---------------------------------------------------------------------------*\
Class
    Foam::CfdDemCoupling

Description
    The particle side of cfdDemFoam: advances the particles (LIGGGHTS in this
    process, or frozen ones read from a file), computes the voidage of each
    cell (centre or divided method), the implicit drag coefficient and mean
    particle velocity the gas equation needs, and after the gas solve the
    force on every particle, equal and opposite to what the gas received.

    Particles are located by index arithmetic on the structured grid the mesh
    was made as (coupling/StructuredGrid), checked against the mesh at start;
    particle records travel point to point between the DEM rank and the rank
    owning their cell (coupling/ParticleRouter).

    Dictionary constant/couplingProperties: see the case READMEs and
    openfoam-solver/cfdDemFoam/README.md.
\*---------------------------------------------------------------------------*/
#ifndef CfdDemCoupling_H
#define CfdDemCoupling_H

#include "fvCFD.H"

#include <memory>
#include <vector>

#include "Vector3.h"
#include "MomentumExchange.h"

namespace rfb
{
class StructuredGrid;
class VoidageSmoother;
class ParticleRouter;
class MomentumExchange;
class LiggghtsHost;
}

namespace Foam
{

class DemCheckpoints;

class CfdDemCoupling
{
public:
    CfdDemCoupling
    (
        const fvMesh& mesh,
        const IOdictionary& dict,
        scalar fluidDensity,
        scalar viscosity,
        bool modelA
    );
    ~CfdDemCoupling();

    //- CFD time step implied by the DEM settings (LIGGGHTS mode), else -1
    scalar couplingTimeStep() const;

    //- Advance the particles one coupling interval; set voidage, Ksl (1/s) and Us
    void evolve
    (
        volScalarField& voidage,
        volScalarField& Ksl,
        volVectorField& Us,
        const volVectorField& U
    );

    //- Forces on the particles from the solved gas (kinematic p)
    void applyForces(const volVectorField& U, const volScalarField& p);

    //- End of the run: the LIGGGHTS commands of liggghtsCoeffs/finalCommands
    //  (e.g. write_restart, write_dump), so that a run can be continued or inspected
    void finish();

    //- At a write time, after the fields: the LIGGGHTS restart of the same time
    //  (DemCheckpoints), so that the run can be continued from it
    void checkpoint();

    //- Delete the hosted LIGGGHTS (before MPI_Finalize); nothing may be called after it
    void close();

    //- One line: voidage range, outside particles, bounded cells, balance
    void report(Ostream& os, const volScalarField& voidage) const;

    //- The gas Courant number of the last CFD step (gasCourantNumber.H): the messages of the
    //  checks name the largest so far, since a gas step too long blows the bed apart too
    void recordGasCourant(scalar Co) { largestCourant_ = max(largestCourant_, Co); }

    scalar demSeconds() const { return demSeconds_; }
    scalar couplingSeconds() const { return couplingSeconds_; }
    label particleCount() const { return globalParticles_; }

private:
    // the mesh as a structured grid (CfdDemCouplingGrid.C)
    void buildGrid(const dictionary& gridDict);
    void findPeriodicAxes(const dictionary& gridDict);  // sets periodic_ from the cyclic patches
    void buildSmoother(scalar length);
    // the particle sources and the checks on the particles (CfdDemCouplingParticles.C)
    void startLiggghts(const dictionary& dict);  // liggghtsCoeffs: variables, files, the host
    void readFrozen(const fileName& file);
    void readFrozenRestart(const fileName& restart, const fileName& caseDir);
    void checkParticlesFinite() const;
    void checkParticlesKept();  // stops when LIGGGHTS lost particles (deleted outside the box)
    // particles to cells and back (CfdDemCouplingExchange.C)
    std::vector<rfb::ExchangeParticle> exchangeParticles() const;
    void locateAndRoute(const volVectorField& U);
    void updateVoidage(volScalarField& voidage);  // from the routed volumes; sets volumeError_

    const fvMesh& mesh_;
    scalar rho_;
    bool modelA_;
    word voidageMethod_;
    bool interpolateFluid_;     // fluidVelocity interpolated (else the cell value, the paper's)
    std::vector<rfb::Vector3> offsets_;
    scalar minVoidage_;
    std::unique_ptr<rfb::StructuredGrid> grid_;
    bool periodic_[3];  // grid axes across the mesh's cyclic patches (Cartesian x y z; cylindrical: [2] axial)
    labelList localCellOfStructured_;
    std::vector<int> structuredOfLocal_;
    std::unique_ptr<rfb::VoidageSmoother> smoother_;  // voidageSmoothingLength > 0
    labelList ownerOfStructured_;
    std::unique_ptr<rfb::ParticleRouter> router_;
    std::unique_ptr<rfb::ParticleRouter> partRouter_;
    std::unique_ptr<rfb::MomentumExchange> exchange_;
    std::unique_ptr<rfb::LiggghtsHost> host_;
    std::unique_ptr<DemCheckpoints> checkpoints_;
    label demStepsPerCfdStep_;
    List<string> finalCommands_;
    scalar demTimeStep_;

    // DEM-side particles (this rank, DEM order): x y z vx vy vz d
    std::vector<double> state_;
    std::vector<int> routedIndex_;       // local particle -> position in the routed list, -1 outside
    // CFD-side particles (received, owner order)
    std::vector<int> receivedCell_;
    std::vector<double> receivedVolume_;
    struct Received { int cell; double v[3]; double d; double x[3]; };
    std::vector<Received> received_;

    label globalParticles_;
    label outsideParticles_;
    label boundedCells_;
    scalar lastImbalance_;
    scalar largestCourant_;  // the gas Courant number, largest so far
    bool warnedOutside_;     // the warning about particles outside the mesh was given
    bool warnedNearlyFull_;  // the warning about a cell voidage below any packing was given
    void checkNearlyFullCells(scalar lowest);  // that warning, and the note of a floating-point stop
    std::string courantNote() const;  // for the checks' messages
    scalar particleVolume_, outsideVolume_, volumeError_;
    scalar demSeconds_, couplingSeconds_;
};

} // namespace Foam

#endif
