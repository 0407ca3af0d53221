#include "LiggghtsHost.H"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "atom.h"
#include "domain.h"
#include "fix_cfd_force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "style_registry.h"
#include "update.h"

namespace
{
// LIGGGHTS 3.8 stops on an error in the script or in a run by writing "ERROR: ..." to its log and
// screen files and calling exit(1): the solver's output would end without a word. While LIGGGHTS
// executes, this names its log; a process that exits from inside LIGGGHTS prints the log's ERROR
// line on stderr (rank 0, which writes the log). An error on one rank only (MPI_Abort) bypasses it.
std::string activeLog;
bool reportingRank = false;

void reportLiggghtsError()
{
    if (activeLog.empty() || !reportingRank) return;
    std::ifstream in(activeLog);
    std::string line, error;
    while (std::getline(in, line))
    {
        if (line.compare(0, 5, "ERROR") == 0) error = line;
    }
    std::fprintf(stderr, "\ncfdDemFoam: LIGGGHTS stopped the run: %s\ncfdDemFoam: (from %s)\n",
                 error.empty() ? "no ERROR line in its log" : error.c_str(), activeLog.c_str());
}

// Marks the calls into LIGGGHTS.
struct InsideLiggghts
{
    explicit InsideLiggghts(const std::string& log) { activeLog = log; }
    ~InsideLiggghts() { activeLog.clear(); }
};
} // namespace

namespace rfb
{

LiggghtsHost::LiggghtsHost
(
    MPI_Comm comm,
    const std::string& script,
    const std::vector<std::pair<std::string, std::string>>& variables,
    const std::string& logFile,
    const std::string& screenFile
)
:
    lmp_(nullptr),
    logFile_(logFile),
    firstRun_(true)
{
    static const bool installed = (std::atexit(reportLiggghtsError) == 0);
    (void)installed;
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    reportingRank = rank == 0;
    InsideLiggghts inside(logFile_);
    std::vector<std::string> words = {"liggghts", "-log", logFile, "-screen", screenFile};
    for (const auto& v : variables)
    {
        words.push_back("-var");
        words.push_back(v.first);
        words.push_back(v.second);
    }
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(&w[0]);
    lmp_ = new LAMMPS_NS::LAMMPS(static_cast<int>(argv.size()), argv.data(), comm);
    trackInstance(lmp_);
    lmp_->input->file(script.c_str());
}

LiggghtsHost::~LiggghtsHost()
{
    untrackInstance(lmp_);
    delete lmp_;
}

void LiggghtsHost::run(long steps)
{
    std::ostringstream command;
    command << "run " << steps << (firstRun_ ? "" : " pre no post no");
    InsideLiggghts inside(logFile_);
    lmp_->input->one(command.str().c_str());
    firstRun_ = false;
}

void LiggghtsHost::command(const std::string& line)
{
    InsideLiggghts inside(logFile_);
    lmp_->input->one(line.c_str());
}

int LiggghtsHost::count() const { return lmp_->atom->nlocal; }

long LiggghtsHost::tag(int i) const { return static_cast<long>(lmp_->atom->tag[i]); }

long LiggghtsHost::globalCount() const { return static_cast<long>(lmp_->atom->natoms); }

void LiggghtsHost::particles(std::vector<double>& state) const
{
    const LAMMPS_NS::Atom* atom = lmp_->atom;
    const int n = atom->nlocal;
    state.resize(7*static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
    {
        double* s = &state[7*static_cast<size_t>(i)];
        // LIGGGHTS wraps periodic coordinates only when it rebuilds its neighbour lists: in
        // between a particle may sit just outside the box; the gas must see it inside.
        double x[3] = {atom->x[i][0], atom->x[i][1], atom->x[i][2]};
        lmp_->domain->remap(x);
        s[0] = x[0]; s[1] = x[1]; s[2] = x[2];
        s[3] = atom->v[i][0]; s[4] = atom->v[i][1]; s[5] = atom->v[i][2];
        s[6] = 2.0*atom->radius[i];
    }
}

namespace
{
LAMMPS_NS::FixCfdForce* forceFix(LAMMPS_NS::LAMMPS* lmp)
{
    for (int i = 0; i < lmp->modify->nfix; ++i)
    {
        if (std::strcmp(lmp->modify->fix[i]->style, "cfd/force") == 0)
        {
            return static_cast<LAMMPS_NS::FixCfdForce*>(lmp->modify->fix[i]);
        }
    }
    return nullptr;
}
}

bool LiggghtsHost::hasForceFix() const { return forceFix(lmp_) != nullptr; }

void LiggghtsHost::setForces(const std::vector<double>& forces)
{
    LAMMPS_NS::FixCfdForce* fix = forceFix(lmp_);
    if (!fix) throw std::runtime_error("the DEM script defines no 'fix ... cfd/force'");
    double** f = fix->forces();
    const int n = lmp_->atom->nlocal;
    if (forces.size() != 3*static_cast<size_t>(n)) throw std::runtime_error("one force per local particle");
    for (int i = 0; i < n; ++i)
    {
        f[i][0] = forces[3*i]; f[i][1] = forces[3*i + 1]; f[i][2] = forces[3*i + 2];
    }
    // with `axis`, the fix takes each force into its particle's basis at these positions
    fix->forcesSet();
}

double LiggghtsHost::timeStep() const { return lmp_->update->dt; }

long LiggghtsHost::step() const { return static_cast<long>(lmp_->update->ntimestep); }

} // namespace rfb
