// CfdDemCoupling, particles to cells and back: each particle located on the grid and its volume
// routed to the ranks owning its cells (coupling/Voidage.h, ParticleRouter.h), the cell voidage
// (and its smoothing), and after the gas solve the force on every particle with the balance check.
#include "CfdDemCoupling.H"

#include <chrono>
#include <sstream>

#include "CfdDemCouplingTools.H"
#include "FloatingPointReport.H"
#include "LiggghtsHost.H"
#include "MomentumExchange.h"
#include "ParticleRouter.h"
#include "StructuredGrid.h"
#include "Voidage.h"
#include "VoidageSmoother.h"
#include "interpolationCellPoint.H"

namespace Foam
{

std::vector<rfb::ExchangeParticle> CfdDemCoupling::exchangeParticles() const
{
    std::vector<rfb::ExchangeParticle> particles(received_.size());
    for (size_t k = 0; k < received_.size(); ++k)
    {
        particles[k].cell = received_[k].cell;
        particles[k].velocity = rfb::Vector3(received_[k].v[0], received_[k].v[1], received_[k].v[2]);
        particles[k].diameter = received_[k].d;
        particles[k].fluidOffset = offsets_.empty() ? rfb::Vector3() : offsets_[k];
    }
    return particles;
}

void CfdDemCoupling::locateAndRoute(const volVectorField& U)
{
    const label n = state_.size()/7;
    std::vector<double> records, parts;
    std::vector<int> destinations, partDestinations;
    routedIndex_.assign(n, -1);
    label outside = 0, routed = 0;
    double particleVolume = 0.0, outsideVolume = 0.0;
    const rfb::VoidageMethod method =
        voidageMethod_ == "divided" ? rfb::VoidageMethod::Divided : rfb::VoidageMethod::Centre;
    std::vector<rfb::VolumePart> pieces;
    for (label i = 0; i < n; ++i)
    {
        const double* s = &state_[7*i];
        const rfb::Vector3 centre(s[0], s[1], s[2]);
        const int cell = grid_->locate(centre);
        const double volume = constant::mathematical::pi/6.0*s[6]*s[6]*s[6];
        particleVolume += volume;
        if (cell < 0) { ++outside; outsideVolume += volume; continue; }
        routedIndex_[i] = routed++;
        records.insert(records.end(), {double(cell), s[3], s[4], s[5], s[6], s[0], s[1], s[2]});
        destinations.push_back(ownerOfStructured_[cell]);
        // the voidage kernel of coupling/Voidage.h; each piece goes to the rank owning its cell.
        // A sphere's 24 divided parts mostly share one to four cells: the parts of one cell are
        // sent as one piece, which cuts what the router moves several times over
        rfb::particleVolumeParts(*grid_, method, centre, 0.5*s[6], pieces);
        const size_t first = parts.size();
        for (const rfb::VolumePart& piece : pieces)
        {
            if (piece.cell < 0) { outsideVolume += piece.volume; continue; }  // counted, not lost
            size_t k = first;
            while (k < parts.size() && parts[k] != double(piece.cell)) k += 2;
            if (k < parts.size()) { parts[k + 1] += piece.volume; continue; }
            parts.insert(parts.end(), {double(piece.cell), piece.volume});
            partDestinations.push_back(ownerOfStructured_[piece.cell]);
        }
    }
    outsideParticles_ = returnReduce(outside, sumOp<label>());
    particleVolume_ = returnReduce(particleVolume, sumOp<scalar>());
    outsideVolume_ = returnReduce(outsideVolume, sumOp<scalar>());
    if (outsideParticles_ > 0 && !warnedOutside_)
    {
        // not a stop: a DEM box larger than the gas mesh may hold particles the gas never sees on
        // purpose; but the voidage and the drag then miss them, which the user should know
        warnedOutside_ = true;
        WarningInFunction
            << outsideParticles_ << " particles are outside the gas mesh at time " << mesh_.time().timeName()
            << " (reported once; the progress lines count them as 'outside mesh'): no gas force acts on them "
            << "and their volume is not in the voidage. The DEM walls should keep the particles inside the mesh"
            << endl;
    }

    const int width = 8;
    const std::vector<double> got = router_->send(records, width, destinations);
    received_.resize(router_->receivedCount());
    for (int k = 0; k < router_->receivedCount(); ++k)
    {
        Received& r = received_[k];
        const double* g = &got[width*k];
        r.cell = localCellOfStructured_[int(g[0])];
        r.v[0] = g[1]; r.v[1] = g[2]; r.v[2] = g[3];
        r.d = g[4];
        r.x[0] = g[5]; r.x[1] = g[6]; r.x[2] = g[7];
    }
    offsets_.clear();
    if (interpolateFluid_)
    {
        // cell-point interpolation of the previous gas field at each particle, as an offset
        // from its cell's value (see MomentumExchange: the gas takes it explicitly)
        const interpolationCellPoint<vector> interpolate(U);
        offsets_.resize(received_.size());
        for (size_t k = 0; k < received_.size(); ++k)
        {
            const point x(received_[k].x[0], received_[k].x[1], received_[k].x[2]);
            offsets_[k] = cfdDemTools::toRfb(interpolate.interpolate(x, received_[k].cell) - U[received_[k].cell]);
        }
    }
    const std::vector<double> gotParts = partRouter_->send(parts, 2, partDestinations);
    receivedCell_.resize(partRouter_->receivedCount());
    receivedVolume_.resize(partRouter_->receivedCount());
    for (int k = 0; k < partRouter_->receivedCount(); ++k)
    {
        receivedCell_[k] = localCellOfStructured_[int(gotParts[2*k])];
        receivedVolume_[k] = gotParts[2*k + 1];
    }
}

void CfdDemCoupling::checkNearlyFullCells(const scalar lowest)
{
    // No packing of equal spheres is denser than voidage 0.26 (face-centred cubic), but the
    // kernels do put more solid than that into a cell smaller than a particle's reach: the cases'
    // 2.3 mm wall cell holds eps 0.127 at the start of every RFB run with the paper's centre
    // voidage (validation/results/stability_map, the 10 G bed), a harmless artifact the bed
    // loosens within 0.02 s. Far below it the drag, as (1-eps)^2/eps^3 (Ergun, eq. 5), is over a
    // thousand times the bulk's (eps 0.05 against 0.4: 1280x) and can blow the gas solve up: the frozen packed annulus on 48 radial cells
    // with voidageMethod divided reaches eps 0.011 and traps at the fourth step
    // (validation/packed_annulus_ergun.py --study). Below 0.05, clear of the cases' 0.127, say so
    // once, and in the trap's message.
    static constexpr scalar nearlyFull = 0.05;
    if (lowest >= nearlyFull)
    {
        rfb::setFloatingPointNote("");
        return;
    }
    std::ostringstream note;
    note << "the lowest cell voidage was " << lowest << " at t = " << mesh_.time().timeName() << " s (voidageMethod "
         << voidageMethod_ << "), far below any packing of spheres (0.26): cells smaller than the particles; a "
         << "voidageSmoothingLength of about one particle diameter or larger cells cure it, a bound minVoidage hides it.";
    rfb::setFloatingPointNote(note.str().c_str());
    if (!warnedNearlyFull_)
    {
        warnedNearlyFull_ = true;
        WarningInFunction << note.str().c_str() << " (reported once; the progress lines give the lowest voidage)"
                          << endl;
    }
}

void CfdDemCoupling::updateVoidage(volScalarField& voidage)
{
    // Voidage from the solid volume each cell received.
    scalarField solid(mesh_.nCells(), 0.0);
    for (size_t k = 0; k < receivedCell_.size(); ++k) solid[receivedCell_[k]] += receivedVolume_[k];
    if (smoother_)
    {
        // the whole grid's solid volume on every rank (each cell is one rank's: a sum of one
        // value and zeros, exact), spread the same way everywhere: any rank count, one result
        std::vector<double> global(grid_->cellCount(), 0.0);
        forAll(solid, celli) global[structuredOfLocal_[celli]] = solid[celli];
        MPI_Allreduce(MPI_IN_PLACE, global.data(), static_cast<int>(global.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
        smoother_->smooth(global);
        forAll(solid, celli) solid[celli] = global[structuredOfLocal_[celli]];
    }
    const scalarField& V = mesh_.V();
    label bounded = 0;
    scalarField& eps = voidage.primitiveFieldRef();
    forAll(eps, celli)
    {
        eps[celli] = 1.0 - solid[celli]/V[celli];
        if (minVoidage_ > 0 && eps[celli] < minVoidage_) { eps[celli] = minVoidage_; ++bounded; }
    }
    boundedCells_ = returnReduce(bounded, sumOp<label>());
    // Without a bound a cell holding more particle volume than its own volume has eps <= 0,
    // and the drag laws divide by eps: stop here with the reason, not with a floating-point trap.
    label empty = 0;
    forAll(eps, celli) if (eps[celli] <= 0) ++empty;
    if (returnReduce(empty, sumOp<label>()) > 0)
    {
        FatalErrorInFunction
            << "voidage <= 0 in " << returnReduce(empty, sumOp<label>()) << " cells (lowest " << gMin(eps)
            << ") at time " << mesh_.time().timeName() << ": the particle volume assigned to them (voidageMethod "
            << voidageMethod_ << ") exceeds their volume. The cells are too small for the particles; use larger "
            << "cells, a voidageSmoothingLength of about one particle diameter, voidageMethod divided, or a bound "
            << "minVoidage in couplingProperties" << courantNote().c_str() << exit(FatalError);
    }
    checkNearlyFullCells(gMin(eps));
    voidage.correctBoundaryConditions();
    // sum over cells of (1 - eps) dV + volume outside the mesh = sum of particle volumes
    {
        const scalar inCells = gSum((1.0 - eps)*V);
        volumeError_ = particleVolume_ > 0
            ? mag(inCells + outsideVolume_ - particleVolume_)/particleVolume_ : 0;
        if (boundedCells_) volumeError_ = -1;  // the bound changes the sum on purpose: reported
    }
}

void CfdDemCoupling::applyForces(const volVectorField& U, const volScalarField& p)
{
    const auto start = std::chrono::steady_clock::now();
    const std::vector<rfb::ExchangeParticle> particles(exchangeParticles());
    std::vector<rfb::Vector3> Ucells(mesh_.nCells());
    forAll(U, celli) Ucells[celli] = cfdDemTools::toRfb(U[celli]);
    const std::vector<rfb::Vector3> drag = exchange_->particleForces(particles, Ucells);

    // Momentum balance of the exchange, summed over all ranks.
    rfb::Vector3 onParticles;
    for (const rfb::Vector3& f : drag) onParticles += f;
    const rfb::Vector3 onGas = exchange_->totalGasForce(Ucells);
    vector sums[2] = {vector(onParticles.x, onParticles.y, onParticles.z), vector(onGas.x, onGas.y, onGas.z)};
    reduce(sums[0], sumOp<vector>());
    reduce(sums[1], sumOp<vector>());
    lastImbalance_ = mag(sums[0] + sums[1])/max(mag(sums[0]), VSMALL);

    // Model A: the gas carries eps grad p, the particles the rest, -V_p grad P.
    const volVectorField gradP(fvc::grad(p));
    std::vector<double> answers(3*drag.size());
    for (size_t k = 0; k < received_.size(); ++k)
    {
        vector f(drag[k].x, drag[k].y, drag[k].z);
        if (modelA_)
        {
            const scalar d = received_[k].d;
            f -= constant::mathematical::pi/6.0*d*d*d*rho_*gradP[received_[k].cell];
        }
        answers[3*k] = f.x(); answers[3*k + 1] = f.y(); answers[3*k + 2] = f.z();
    }
    const std::vector<double> back = router_->reply(answers, 3);
    if (host_)
    {
        std::vector<double> forces(state_.size()/7*3, 0.0);
        label bad = -1;
        for (size_t i = 0; i < routedIndex_.size(); ++i)
        {
            const int r = routedIndex_[i];
            if (r < 0) continue;  // outside the mesh: no gas, no force (counted in report)
            forces[3*i] = back[3*r]; forces[3*i + 1] = back[3*r + 1]; forces[3*i + 2] = back[3*r + 2];
            if (bad < 0 && !(std::isfinite(forces[3*i]) && std::isfinite(forces[3*i + 1]) && std::isfinite(forces[3*i + 2])))
            {
                bad = i;
            }
        }
        // a non-finite force would be integrated into every particle it touches: stop here
        if (returnReduce(bad >= 0 ? 1 : 0, sumOp<label>()) > 0)
        {
            if (bad >= 0)
            {
                const double* x = &state_[7*bad];
                Pout<< "cfdDemFoam: the gas force on particle " << host_->tag(bad) << " at (" << x[0] << " "
                    << x[1] << " " << x[2] << ") is (" << forces[3*bad] << " " << forces[3*bad + 1] << " "
                    << forces[3*bad + 2] << ")" << endl;
            }
            FatalErrorInFunction
                << "a gas force on the particles is not finite at time " << mesh_.time().timeName()
                << " (the particle is named above): the gas solve diverged or a cell's voidage is 0; check the "
                << "CFD time step (demTimeStep x demStepsPerCfdStep) against the gas Courant number" << exit(FatalError);
        }
        host_->setForces(forces);
    }
    couplingSeconds_ += cfdDemTools::secondsSince(start);
}

} // namespace Foam
