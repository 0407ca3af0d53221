// CfdDemCoupling, the particle sources: LIGGGHTS hosted in this process (set up from
// liggghtsCoeffs) or a frozen bed read from a file or a LIGGGHTS restart, and the checks made on
// the particles after every DEM interval.
#include "CfdDemCoupling.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "CfdDemCouplingTools.H"
#include "DemCheckpoints.H"
#include "LiggghtsHost.H"

namespace Foam
{

void CfdDemCoupling::startLiggghts(const dictionary& dict)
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
    checkpoints_.reset(new DemCheckpoints(mesh_.time(), coeffs));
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
    Info<< "cfdDemFoam: LIGGGHTS set-up took " << cfdDemTools::secondsSince(start) << " s" << endl;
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

} // namespace Foam
