#include "DemCheckpoints.H"

#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "LiggghtsHost.H"
#include "fileNameList.H"

namespace Foam
{

namespace
{
const word prefix("dem_");
const word suffix(".restart");
}

DemCheckpoints::DemCheckpoints(const Time& time, const dictionary& coeffs)
:
    time_(time),
    enabled_(coeffs.lookupOrDefault<bool>("checkpoint", true)),
    kept_(coeffs.lookupOrDefault<label>("checkpointsKept", 2)),
    dir_(time.globalPath()/"checkpoints")
{
    if (kept_ < 1)
    {
        FatalIOErrorInFunction(coeffs)
            << "checkpointsKept " << kept_ << " must be >= 1 (the restart a run continues from)"
            << exit(FatalIOError);
    }
    if (time.value() > 0)
    {
        const fileName restart(dir_/(prefix + time.timeName() + suffix));
        if (!isFile(restart) || recordedStep(restart) < 0)
        {
            FatalIOErrorInFunction(coeffs)
                << "the run starts at the written time " << time.timeName() << " s, but " << restart
                << " (the particles of that time) or its .info does not exist: the gas fields would be continued "
                << "with other particles. Continue from the time named in " << dir_/"latest"
                << ", or start from 0" << exit(FatalIOError);
        }
        resumeFile_ = restart;
    }
}

namespace
{
// Write `text` to `path` whole: into path.tmp, then renamed (a reader sees the old or the new).
void writeWhole(const fileName& path, const std::string& text)
{
    const fileName tmp(path + ".tmp");
    std::ofstream out(tmp.c_str());
    out << text;
    out.close();
    if (!out)
    {
        FatalErrorInFunction << "cannot write " << tmp << " (disk full or folder not writable?)" << exit(FatalError);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
    {
        FatalErrorInFunction << "cannot rename " << tmp << " to " << path << exit(FatalError);
    }
}
}

label DemCheckpoints::recordedStep(const fileName& restart)
{
    const fileName info(restart.lessExt() + ".info");
    std::ifstream in(info.c_str());
    std::string key;
    long step = -1;
    while (in >> key)
    {
        if (key == "step") in >> step;
    }
    return step;
}

void DemCheckpoints::write(rfb::LiggghtsHost& host) const
{
    if (!enabled_ || !time_.writeTime()) return;
    if (Pstream::master()) mkDir(dir_);
    const fileName restart(dir_/(prefix + time_.timeName() + suffix));
    host.command("write_restart " + restart);  // collective: every rank has passed its field write
    MPI_Barrier(MPI_COMM_WORLD);
    if (Pstream::master())
    {
        // the .info makes the checkpoint complete; latest names the newest complete one
        const std::string text = "time " + time_.timeName() + "\nstep " + std::to_string(host.step()) + "\n";
        writeWhole(restart.lessExt() + ".info", text);
        writeWhole(dir_/"latest", text + "restart " + restart + "\n");
        prune();
    }
}

void DemCheckpoints::prune() const
{
    // the newest kept_ restart files by time, and the one a run continues from
    fileNameList files(readDir(dir_, fileName::FILE));
    List<std::pair<scalar, fileName>> restarts;
    for (const fileName& f : files)
    {
        const std::string& s = f;
        if (s.size() > prefix.size() + suffix.size() && s.compare(0, prefix.size(), prefix) == 0
            && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0)
        {
            scalar t = 0;
            if (readScalar(s.substr(prefix.size(), s.size() - prefix.size() - suffix.size()), t))
            {
                restarts.append({t, dir_/f});
            }
        }
    }
    std::sort(restarts.begin(), restarts.end(),
              [](const std::pair<scalar, fileName>& a, const std::pair<scalar, fileName>& b) { return a.first > b.first; });
    for (label k = kept_; k < restarts.size(); ++k)
    {
        if (restarts[k].second == resumeFile_) continue;
        rm(restarts[k].second.lessExt() + ".info");  // incomplete first, then the restart
        rm(restarts[k].second);
    }
}

} // namespace Foam
