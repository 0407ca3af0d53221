#include "CfdDemCoupling.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "DemCheckpoints.H"
#include "LiggghtsHost.H"
#include "MomentumExchange.h"
#include "ParticleRouter.h"
#include "StructuredGrid.h"
#include "Voidage.h"
#include "VoidageSmoother.h"
#include "cyclicPolyPatch.H"
#include "interpolationCellPoint.H"

namespace
{

double secondsSince(const std::chrono::steady_clock::time_point& start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Sorted distinct values of `values` gathered over all ranks, merged within `tolerance`.
std::vector<double> distinctValues(std::vector<double> values, double tolerance)
{
    using namespace Foam;
    List<scalarList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = scalarList(values.begin(), values.end());
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    values.clear();
    for (const scalarList& part : all) values.insert(values.end(), part.begin(), part.end());
    std::sort(values.begin(), values.end());
    std::vector<double> distinct;
    for (const double v : values)
    {
        if (distinct.empty() || v - distinct.back() > tolerance) distinct.push_back(v);
    }
    return distinct;
}

rfb::Vector3 toRfb(const Foam::vector& v) { return rfb::Vector3(v.x(), v.y(), v.z()); }

} // namespace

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
    if (smoothing > 0) buildSmoother(dict.subDict("grid"), smoothing);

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
        const dictionary& coeffs = dict.subDict("liggghtsCoeffs");
        demTimeStep_ = coeffs.get<scalar>("demTimeStep");
        demStepsPerCfdStep_ = coeffs.get<label>("demStepsPerCfdStep");
        if (demTimeStep_ <= 0 || demStepsPerCfdStep_ < 1)
        {
            FatalIOErrorInFunction(coeffs)
                << "demTimeStep must be > 0 and demStepsPerCfdStep >= 1" << exit(FatalIOError);
        }
        // One source of truth: the DEM script gets the time step, the coupling interval and
        // the frame from this dictionary as LIGGGHTS variables.
        std::vector<std::pair<std::string, std::string>> variables;
        auto add = [&variables](const std::string& name, scalar value)
        {
            std::ostringstream s;
            s.precision(17);
            s << value;
            variables.push_back({name, s.str()});
        };
        add("demTimeStep", demTimeStep_);
        add("couplingSteps", demStepsPerCfdStep_);
        const dictionary frame(dict.subOrEmptyDict("frame"));
        const vector omega(frame.lookupOrDefault<vector>("omega", Zero));
        const vector origin(frame.lookupOrDefault<vector>("origin", Zero));
        add("omegaX", omega.x()); add("omegaY", omega.y()); add("omegaZ", omega.z());
        add("originX", origin.x()); add("originY", origin.y()); add("originZ", origin.z());
        // a run continued from a checkpoint reads its particles from it (DemCheckpoints.H)
        checkpoints_.reset(new DemCheckpoints(mesh.time(), coeffs));
        variables.push_back({"resumed", checkpoints_->resumeFile().empty() ? "0" : "1"});
        variables.push_back({"checkpoint", checkpoints_->resumeFile().empty() ? "none" : checkpoints_->resumeFile()});
        // names the solver sets: the script must not get a second, conflicting value
        std::vector<std::string> reserved;
        for (const auto& v : variables) reserved.push_back(v.first);
        const dictionary extra(coeffs.subOrEmptyDict("variables"));
        for (const entry& e : extra)
        {
            // strings (quoted, $VARS expanded), words and numbers, one token each
            ITstream& is = e.stream();
            token t(is);
            std::string value;
            if (t.isString())
            {
                string text(t.stringToken());
                text.expand();
                value = text;
            }
            else if (t.isWord())
            {
                value = t.wordToken();
            }
            else if (t.isNumber())
            {
                std::ostringstream s;
                s.precision(17);
                s << t.number();
                value = s.str();
            }
            else
            {
                FatalIOErrorInFunction(coeffs)
                    << "variables/" << e.keyword() << ": expected one string, word or number"
                    << exit(FatalIOError);
            }
            if (std::find(reserved.begin(), reserved.end(), e.keyword()) != reserved.end())
            {
                FatalIOErrorInFunction(coeffs)
                    << "variables/" << e.keyword() << ": the name is reserved, cfdDemFoam sets it itself "
                    << "(reserved: demTimeStep couplingSteps omegaX omegaY omegaZ originX originY originZ "
                    << "resumed checkpoint)" << exit(FatalIOError);
            }
            variables.push_back({e.keyword(), value});
        }
        finalCommands_ = coeffs.lookupOrDefault<List<string>>("finalCommands", List<string>());
        for (string& line : finalCommands_) line.expand();
        const fileName script(coeffs.get<fileName>("script").expand());
        if (!isFile(script))
        {
            FatalIOErrorInFunction(coeffs) << "DEM script " << script << " not found" << exit(FatalIOError);
        }
        const fileName logFile(coeffs.lookupOrDefault<fileName>("log", "log.liggghts").expand());
        const fileName screenFile(coeffs.lookupOrDefault<fileName>("screen", "screen.liggghts").expand());
        // LIGGGHTS aborts the whole MPI job when it cannot open these, and its message goes to
        // the screen file it could not open: say which file it is here instead
        for (const auto& entry : {std::make_pair("log", logFile), std::make_pair("screen", screenFile)})
        {
            label bad = 0;
            if (Pstream::master())
            {
                std::FILE* f = std::fopen(entry.second.c_str(), "a");
                if (f) std::fclose(f); else bad = 1;
            }
            if (returnReduce(bad, sumOp<label>()))
            {
                FatalIOErrorInFunction(coeffs)
                    << "liggghtsCoeffs/" << entry.first << ": cannot write " << entry.second
                    << " (disk full or folder not writable?)" << exit(FatalIOError);
            }
        }
        const auto start = std::chrono::steady_clock::now();
        host_.reset(new rfb::LiggghtsHost(MPI_COMM_WORLD, script, variables, logFile, screenFile));
        Info<< "cfdDemFoam: LIGGGHTS set-up took " << secondsSince(start) << " s" << endl;
        if (!host_->hasForceFix())
        {
            FatalIOErrorInFunction(coeffs)
                << "the DEM script " << script << " defines no 'fix ID all cfd/force': the gas "
                << "could not push the particles" << exit(FatalIOError);
        }
        if (!checkpoints_->resumeFile().empty()
         && host_->step() != DemCheckpoints::recordedStep(checkpoints_->resumeFile()))
        {
            FatalIOErrorInFunction(coeffs)
                << "the run continues from " << checkpoints_->resumeFile() << " (DEM step "
                << DemCheckpoints::recordedStep(checkpoints_->resumeFile()) << "), but after the DEM script "
                << script << " LIGGGHTS is at step " << host_->step() << ": the script did not read it. "
                << "Read the bed with: if \"${resumed} == 1\" then \"read_restart ${checkpoint}\" else ..."
                << exit(FatalIOError);
        }
        globalParticles_ = host_->globalCount();
        Info<< "cfdDemFoam: LIGGGHTS hosted in-process, " << globalParticles_ << " particles, "
            << demStepsPerCfdStep_ << " DEM steps of " << demTimeStep_ << " s per CFD step" << endl;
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

void CfdDemCoupling::buildGrid(const dictionary& gridDict)
{
    const word type(gridDict.get<word>("type"));
    const pointField& points = mesh_.points();
    const boundBox box(points, true);
    const scalar tolerance = 1e-9*box.mag();
    if (type == "cartesian")
    {
        std::vector<double> xs, ys, zs;
        for (const point& p : points) { xs.push_back(p.x()); ys.push_back(p.y()); zs.push_back(p.z()); }
        grid_.reset
        (
            new rfb::CartesianGrid
            (
                rfb::GradedAxis(distinctValues(xs, tolerance)),
                rfb::GradedAxis(distinctValues(ys, tolerance)),
                rfb::GradedAxis(distinctValues(zs, tolerance))
            )
        );
    }
    else if (type == "cylindrical")
    {
        const vector origin(gridDict.get<vector>("origin"));
        vector axis(gridDict.get<vector>("axis"));
        axis /= mag(axis);
        vector e1(gridDict.get<vector>("reference"));
        e1 -= axis*(e1 & axis);
        e1 /= mag(e1);
        const vector e2(axis ^ e1);
        std::vector<double> rs, zs, thetas;
        for (const point& p : points)
        {
            const vector d(p - origin);
            const scalar a = d & e1, b = d & e2;
            rs.push_back(std::sqrt(a*a + b*b));
            zs.push_back(d & axis);
            scalar theta = std::atan2(b, a);
            if (theta < -0.5*tolerance/box.mag()) theta += constant::mathematical::twoPi;
            thetas.push_back(theta);
        }
        const std::vector<double> distinctTheta(distinctValues(thetas, 1e-9));
        int nTheta = static_cast<int>(distinctTheta.size());
        if (nTheta > 1 && constant::mathematical::twoPi - distinctTheta.back() < 1e-9) --nTheta;
        for (int j = 0; j < nTheta; ++j)
        {
            if (mag(distinctTheta[j] - j*constant::mathematical::twoPi/nTheta) > 1e-6)
            {
                FatalIOErrorInFunction(gridDict)
                    << "mesh points are not on " << nTheta << " equal sectors from 'reference' "
                    << e1 << ": the cylindrical grid does not describe this mesh" << exit(FatalIOError);
            }
        }
        grid_.reset
        (
            new rfb::CylindricalGrid
            (
                toRfb(origin), toRfb(axis), toRfb(e1),
                rfb::GradedAxis(distinctValues(rs, tolerance)), nTheta,
                rfb::GradedAxis(distinctValues(zs, tolerance))
            )
        );
    }
    else
    {
        FatalIOErrorInFunction(gridDict)
            << "grid type " << type << " is unknown; valid: cartesian cylindrical" << exit(FatalIOError);
    }

    // Each structured cell must be exactly one mesh cell.
    const label nStructured = grid_->cellCount();
    structuredOfLocal_.assign(mesh_.nCells(), -1);
    localCellOfStructured_.setSize(nStructured, -1);
    ownerOfStructured_.setSize(nStructured, -1);
    label clashes = 0;
    forAll(mesh_.C(), celli)
    {
        const label s = grid_->locate(toRfb(mesh_.C()[celli]));
        if (s < 0 || localCellOfStructured_[s] >= 0) { ++clashes; continue; }
        localCellOfStructured_[s] = celli;
        structuredOfLocal_[celli] = s;
        ownerOfStructured_[s] = Pstream::myProcNo();
    }
    Pstream::listCombineGather(ownerOfStructured_, maxEqOp<label>());
    Pstream::listCombineScatter(ownerOfStructured_);
    reduce(clashes, sumOp<label>());
    const label missing = std::count(ownerOfStructured_.begin(), ownerOfStructured_.end(), -1);
    if (clashes || missing || nStructured != returnReduce(mesh_.nCells(), sumOp<label>()))
    {
        FatalIOErrorInFunction(gridDict)
            << "the " << type << " grid (" << nStructured << " cells) does not match the mesh ("
            << returnReduce(mesh_.nCells(), sumOp<label>()) << " cells): " << clashes
            << " cells unplaced, " << missing << " grid cells without a mesh cell" << exit(FatalIOError);
    }
    Info<< "cfdDemFoam: " << type << " grid of " << nStructured << " cells matches the mesh" << endl;
}

void CfdDemCoupling::buildSmoother(const dictionary& gridDict, scalar length)
{
    // periodic grid axes from the mesh's cyclic patches (the slices' front and back)
    bool periodic[3] = {false, false, false};
    const bool cylindrical = gridDict.get<word>("type") == "cylindrical";
    vector axis(cylindrical ? gridDict.get<vector>("axis") : vector(0, 0, 1));
    axis /= mag(axis);
    for (const polyPatch& patch : mesh_.boundaryMesh())
    {
        if (!isA<cyclicPolyPatch>(patch)) continue;
        const label faces = returnReduce(patch.size(), sumOp<label>());
        vector n(patch.size() ? vector(patch.faceNormals()[0]) : vector::zero);
        reduce(n, maxMagSqrOp<vector>());
        if (!faces) continue;
        n /= mag(n);
        int across = -1;
        if (cylindrical) { if (mag(n & axis) > 0.99) across = 2; }
        else { for (int d = 0; d < 3; ++d) if (mag(n[d]) > 0.99) across = d; }
        if (across < 0)
        {
            FatalErrorInFunction
                << "voidageSmoothingLength: the cyclic patch " << patch.name() << " (normal " << n
                << ") is not across an axis of the " << gridDict.get<word>("type") << " grid: the smoothing "
                << "would not know where the volume goes" << exit(FatalError);
        }
        periodic[across] = true;
    }
    smoother_.reset(new rfb::VoidageSmoother(*grid_, length, periodic));
    Info<< "cfdDemFoam: voidage smoothed over " << length << " m (" << smoother_->steps()
        << " diffusion steps per coupling step, the whole grid on every rank)" << endl;
}

void CfdDemCoupling::readFrozen(const fileName& file)
{
    // x y z d per line (m); '#' starts a comment. Every rank reads the file and keeps a
    // round-robin share, as a DEM decomposition would, so the routing path is the same.
    std::ifstream in(file);
    if (!in)
    {
        FatalErrorInFunction << "cannot read frozen particles from " << file << exit(FatalError);
    }
    std::string line;
    label index = 0, lineNo = 0;
    while (std::getline(in, line))
    {
        ++lineNo;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        double x, y, z, d;
        if (!(s >> x >> y >> z >> d) || !(d > 0))
        {
            FatalErrorInFunction << file << " line " << lineNo << ": expected 'x y z d' with d > 0, got '"
                << line.c_str() << "'" << exit(FatalError);
        }
        if (index++ % Pstream::nProcs() == Pstream::myProcNo())
        {
            state_.insert(state_.end(), {x, y, z, 0.0, 0.0, 0.0, d});
        }
    }
    globalParticles_ = index;
    Info<< "cfdDemFoam: " << index << " frozen particles from " << file << endl;
}

void CfdDemCoupling::readFrozenRestart(const fileName& restart, const fileName& caseDir)
{
    // The particles of a LIGGGHTS restart file, read once by a LIGGGHTS instance that never
    // steps: positions and diameters of the bed, velocities set to zero.
    if (!isFile(restart))
    {
        FatalErrorInFunction << "frozenCoeffs/restart " << restart << " not found" << exit(FatalError);
    }
    const fileName script(caseDir/"frozen_restart.liggghts");
    if (Pstream::master())
    {
        OFstream os(script);
        os  << "atom_style granular\natom_modify map array\ncommunicate single vel yes\nnewton off\n"
            << "read_restart " << restart.c_str() << "\n";
    }
    MPI_Barrier(MPI_COMM_WORLD);
    rfb::LiggghtsHost host(MPI_COMM_WORLD, script, {}, caseDir/"log.frozen_restart", caseDir/"screen.frozen_restart");
    host.particles(state_);
    for (size_t i = 0; i < state_.size()/7; ++i) state_[7*i + 3] = state_[7*i + 4] = state_[7*i + 5] = 0.0;
    globalParticles_ = host.globalCount();
    Info<< "cfdDemFoam: " << globalParticles_ << " frozen particles from the restart " << restart << endl;
}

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
        // the voidage kernel of coupling/Voidage.h; each piece goes to the rank owning its cell
        rfb::particleVolumeParts(*grid_, method, centre, 0.5*s[6], pieces);
        for (const rfb::VolumePart& piece : pieces)
        {
            if (piece.cell < 0) { outsideVolume += piece.volume; continue; }  // counted, not lost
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
            offsets_[k] = toRfb(interpolate.interpolate(x, received_[k].cell) - U[received_[k].cell]);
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
        demSeconds_ += secondsSince(start);
        checkParticlesKept();
        checkParticlesFinite();
    }
    const auto start = std::chrono::steady_clock::now();
    locateAndRoute(U);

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
            << "cells, voidageMethod divided, or a bound minVoidage in couplingProperties" << courantNote().c_str()
            << exit(FatalError);
    }
    voidage.correctBoundaryConditions();
    // sum over cells of (1 - eps) dV + volume outside the mesh = sum of particle volumes
    {
        const scalar inCells = gSum((1.0 - eps)*V);
        volumeError_ = particleVolume_ > 0
            ? mag(inCells + outsideVolume_ - particleVolume_)/particleVolume_ : 0;
        if (boundedCells_) volumeError_ = -1;  // the bound changes the sum on purpose: reported
    }

    // Drag coefficients from the voidage and slip at the start of the step.
    const std::vector<rfb::ExchangeParticle> particles(exchangeParticles());
    std::vector<double> epsCells(eps.begin(), eps.end());
    std::vector<rfb::Vector3> Ucells(mesh_.nCells());
    forAll(U, celli) Ucells[celli] = toRfb(U[celli]);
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
    couplingSeconds_ += secondsSince(start);
}

std::string CfdDemCoupling::courantNote() const
{
    // the stability map (docs/stability.md): coupled runs blew apart from a gas Courant number of
    // about 4 on when only the CFD step grew
    if (largestCourant_ <= 1) return std::string();
    std::ostringstream note;
    note << ". The gas Courant number reached " << largestCourant_ << " (above 1): the CFD step "
         << "(demTimeStep x demStepsPerCfdStep) may be too long for the gas; fewer demStepsPerCfdStep shorten it";
    return note.str();
}

void CfdDemCoupling::checkParticlesKept()
{
    // LIGGGHTS deletes a particle that leaves a non-periodic box without a word (its lost-atom
    // check runs only at thermo output): the gas would go on without its volume and its drag.
    // A diverged DEM (a time step too long for the springs) blows the bed apart this way within
    // a few steps, before any overlap grows. More particles (an insertion) are taken as they come.
    const label count = returnReduce(label(state_.size()/7), sumOp<label>());
    if (count < globalParticles_)
    {
        FatalErrorInFunction
            << globalParticles_ - count << " of " << globalParticles_ << " particles were lost in the DEM steps to time "
            << mesh_.time().timeName() << " (DEM step " << host_->step() << "): they left the simulation box, "
            << "where LIGGGHTS deletes them. The DEM diverged (demTimeStep against the contact time: see the warnings "
            << "of fix stability/guard in the DEM log) or a wall lets particles through" << courantNote().c_str()
            << exit(FatalError);
    }
    globalParticles_ = count;
}

void CfdDemCoupling::checkParticlesFinite() const
{
    // A particle whose position, velocity or size is not finite (the DEM diverged: a time step
    // too large for the contact stiffness, an overlap blown up) would put NaN into the voidage
    // and the gas: found here, at once, with the particle and the step, and never passed on.
    const label n = state_.size()/7;
    label bad = -1;
    for (label i = 0; i < n && bad < 0; ++i)
    {
        for (int c = 0; c < 7; ++c) if (!std::isfinite(state_[7*i + c])) { bad = i; break; }
    }
    if (returnReduce(bad >= 0 ? 1 : 0, sumOp<label>()) == 0) return;
    if (bad >= 0)
    {
        const double* s = &state_[7*bad];
        Pout<< "cfdDemFoam: particle " << (host_ ? host_->tag(bad) : bad) << ": position (" << s[0] << " " << s[1]
            << " " << s[2] << "), velocity (" << s[3] << " " << s[4] << " " << s[5] << "), diameter " << s[6] << endl;
    }
    FatalErrorInFunction
        << "a particle's position, velocity or diameter is not finite after the DEM steps to time "
        << mesh_.time().timeName() << (host_ ? " (DEM step " + std::to_string(host_->step()) + ")" : std::string())
        << ", particle named above: the DEM diverged. Check demTimeStep against the contact time "
        << "(paper: dt < T_d / 10) and the largest overlap" << courantNote().c_str() << exit(FatalError);
}

void CfdDemCoupling::applyForces(const volVectorField& U, const volScalarField& p)
{
    const auto start = std::chrono::steady_clock::now();
    const std::vector<rfb::ExchangeParticle> particles(exchangeParticles());
    std::vector<rfb::Vector3> Ucells(mesh_.nCells());
    forAll(U, celli) Ucells[celli] = toRfb(U[celli]);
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
    couplingSeconds_ += secondsSince(start);
}

void CfdDemCoupling::report(Ostream& os, const volScalarField& voidage) const
{
    os  << "voidage " << gMin(voidage.primitiveField()) << " to " << gMax(voidage.primitiveField())
        << ", particles " << globalParticles_ << " (outside mesh " << outsideParticles_ << ")"
        << ", bounded cells " << boundedCells_ << ", solid volume error "
        << (volumeError_ < 0 ? word("n/a (bound bit)") : word(Foam::name(volumeError_)))
        << ", exchange imbalance " << lastImbalance_;
}

} // namespace Foam
