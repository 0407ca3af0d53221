// CfdDemCoupling: construction (models, then the particle source) and one coupling interval, in order.
// The parts: CfdDemCouplingGrid.C (the mesh as a structured grid), CfdDemCouplingParticles.C
// (where the particles come from: LIGGGHTS or a frozen bed, and the checks on them),
// CfdDemCouplingExchange.C (particles to cells and back: voidage, drag, forces).
#include "CfdDemCoupling.H"

#include <chrono>

#include "CfdDemCouplingTools.H"
#include "DemCheckpoints.H"
#include "LiggghtsHost.H"
#include "MomentumExchange.h"
#include "ParticleRouter.h"
#include "StructuredGrid.h"
#include "VoidageSmoother.h"

namespace Foam
{

CfdDemCoupling::CfdDemCoupling
(
    const fvMesh& mesh,
    const IOdictionary& dict,
    scalar fluidDensity,
    scalar viscosity,
    bool modelA
)
:
    mesh_(mesh),
    rho_(fluidDensity),
    modelA_(modelA),
    voidageMethod_(dict.lookupOrDefault<word>("voidageMethod", "centre")),
    interpolateFluid_(false),
    minVoidage_(dict.lookupOrDefault<scalar>("minVoidage", 0.0)),
    demStepsPerCfdStep_(0),
    demTimeStep_(-1),
    globalParticles_(0),
    outsideParticles_(0),
    boundedCells_(0),
    lastImbalance_(0),
    largestCourant_(0),
    warnedOutside_(false),
    warnedNearlyFull_(false),
    particleVolume_(0),
    outsideVolume_(0),
    volumeError_(0),
    demSeconds_(0),
    couplingSeconds_(0)
{
    if (voidageMethod_ != "centre" && voidageMethod_ != "divided")
    {
        FatalIOErrorInFunction(dict)
            << "voidageMethod " << voidageMethod_ << " is unknown; valid: centre divided"
            << exit(FatalIOError);
    }
    const word fluidVelocity(dict.lookupOrDefault<word>("fluidVelocity", "cell"));
    if (fluidVelocity != "cell" && fluidVelocity != "interpolated")
    {
        FatalIOErrorInFunction(dict)
            << "fluidVelocity " << fluidVelocity << " is unknown; valid: cell interpolated" << exit(FatalIOError);
    }
    interpolateFluid_ = fluidVelocity == "interpolated";
    if (minVoidage_ < 0 || minVoidage_ >= 1)
    {
        FatalIOErrorInFunction(dict)
            << "minVoidage " << minVoidage_ << " must be in [0, 1) (0: no bound)" << exit(FatalIOError);
    }
    const word dragName(dict.lookupOrDefault<word>("dragModel", "ErgunWenYu"));
    const rfb::DragLaw law = rfb::dragLawByName(dragName);
    if (!law)
    {
        wordList names;
        for (const std::string& n : rfb::dragLawNames()) names.append(word(n));
        FatalIOErrorInFunction(dict)
            << "dragModel " << dragName << " is unknown; valid: " << names << exit(FatalIOError);
    }
    exchange_.reset(new rfb::MomentumExchange(law, fluidDensity, viscosity*fluidDensity, modelA ? 1.0 : 0.0));
    router_.reset(new rfb::ParticleRouter(MPI_COMM_WORLD));
    partRouter_.reset(new rfb::ParticleRouter(MPI_COMM_WORLD));

    buildGrid(dict.subDict("grid"));
    const scalar smoothing = dict.lookupOrDefault<scalar>("voidageSmoothingLength", 0.0);
    if (smoothing < 0)
    {
        FatalIOErrorInFunction(dict)
            << "voidageSmoothingLength " << smoothing << " must be >= 0 (m; 0: no smoothing)" << exit(FatalIOError);
    }
    if (smoothing > 0) buildSmoother(smoothing);

    const word source(dict.get<word>("particles"));
    if (source == "frozen")
    {
        const dictionary& coeffs = dict.subDict("frozenCoeffs");
        if (coeffs.found("restart"))
        {
            readFrozenRestart(coeffs.get<fileName>("restart").expand(), mesh.time().path());
        }
        else
        {
            readFrozen(coeffs.get<fileName>("file").expand());
        }
    }
    else if (source == "liggghts")
    {
        startLiggghts(dict);
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "particles " << source << " is unknown; valid: frozen liggghts" << exit(FatalIOError);
    }
}

CfdDemCoupling::~CfdDemCoupling()
{}

void CfdDemCoupling::finish()
{
    if (!host_) return;
    for (const string& line : finalCommands_)
    {
        Info<< "cfdDemFoam: LIGGGHTS: " << line.c_str() << endl;
        host_->command(line);
    }
}

void CfdDemCoupling::checkpoint()
{
    if (host_ && checkpoints_) checkpoints_->write(*host_);
}

void CfdDemCoupling::close()
{
    host_.reset();
}

scalar CfdDemCoupling::couplingTimeStep() const
{
    return host_ ? demTimeStep_*demStepsPerCfdStep_ : -1;
}

void CfdDemCoupling::evolve
(
    volScalarField& voidage,
    volScalarField& Ksl,
    volVectorField& Us,
    const volVectorField& U
)
{
    if (host_)
    {
        const auto start = std::chrono::steady_clock::now();
        host_->run(demStepsPerCfdStep_);
        host_->particles(state_);
        demSeconds_ += cfdDemTools::secondsSince(start);
        checkParticlesKept();
        checkParticlesFinite();
    }
    const auto start = std::chrono::steady_clock::now();
    locateAndRoute(U);

    updateVoidage(voidage);
    const scalarField& eps = voidage.primitiveField();
    const scalarField& V = mesh_.V();

    // Drag coefficients from the voidage and slip at the start of the step.
    const std::vector<rfb::ExchangeParticle> particles(exchangeParticles());
    std::vector<double> epsCells(eps.begin(), eps.end());
    std::vector<rfb::Vector3> Ucells(mesh_.nCells());
    forAll(U, celli) Ucells[celli] = cfdDemTools::toRfb(U[celli]);
    exchange_->computeCoefficients(particles, epsCells, Ucells, mesh_.nCells());
    const std::vector<double>& K = exchange_->cellCoefficient();
    const std::vector<rfb::Vector3>& KV = exchange_->cellMomentum();
    forAll(Ksl, celli)
    {
        Ksl[celli] = K[celli]/(rho_*V[celli]);
        Us[celli] = K[celli] > 0 ? vector(KV[celli].x, KV[celli].y, KV[celli].z)/K[celli] : vector::zero;
    }
    Ksl.correctBoundaryConditions();
    Us.correctBoundaryConditions();
    couplingSeconds_ += cfdDemTools::secondsSince(start);
}

void CfdDemCoupling::report(Ostream& os, const volScalarField& voidage) const
{
    os  << "voidage " << gMin(voidage.primitiveField()) << " to " << gMax(voidage.primitiveField())
        << ", particles " << globalParticles_ << " (outside mesh " << outsideParticles_ << ")"
        << ", solid outside the mesh " << (particleVolume_ > 0 ? outsideVolume_/particleVolume_ : 0.0)
        << ", bounded cells " << boundedCells_ << ", solid volume error "
        << (volumeError_ < 0 ? word("n/a (bound bit)") : word(Foam::name(volumeError_)))
        << ", exchange imbalance " << lastImbalance_;
}

} // namespace Foam
