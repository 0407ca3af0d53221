/*---------------------------------------------------------------------------*\
    LiggghtsHost: a LIGGGHTS instance inside the CFD process, on the same MPI
    communicator (as CFDEM does), with our styles registered. Plain C++11 with
    LIGGGHTS headers only (none of OpenFOAM's, whose macros clash with them).
\*---------------------------------------------------------------------------*/
#ifndef LiggghtsHost_H
#define LiggghtsHost_H

#include <mpi.h>

#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS { class LAMMPS; }

namespace rfb
{

class LiggghtsHost
{
public:
    // variables: handed to the script as LIGGGHTS index variables (-var NAME VALUE).
    LiggghtsHost
    (
        MPI_Comm comm,
        const std::string& script,
        const std::vector<std::pair<std::string, std::string>>& variables,
        const std::string& logFile,
        const std::string& screenFile
    );
    ~LiggghtsHost();

    // Advance the DEM by `steps` steps (set-up only on the first call).
    void run(long steps);

    // Any LIGGGHTS command (e.g. write_restart at the end of a run).
    void command(const std::string& line);

    // Local particles: x y z vx vy vz d per particle, in LIGGGHTS' local order.
    void particles(std::vector<double>& state) const;
    int count() const;
    // LIGGGHTS' id of local particle i (for messages).
    long tag(int i) const;
    long globalCount() const;

    // Fluid force on each local particle (3 per particle, same order as particles());
    // needs a `fix ... cfd/force` in the script.
    void setForces(const std::vector<double>& forces);
    bool hasForceFix() const;

    double timeStep() const;
    // The DEM step counter (LIGGGHTS' ntimestep, kept in restart files).
    long step() const;
    LAMMPS_NS::LAMMPS* lammps() { return lmp_; }

private:
    LAMMPS_NS::LAMMPS* lmp_;
    std::string logFile_;  // named on stderr when LIGGGHTS stops the process (LiggghtsHost.C)
    bool firstRun_;
};

} // namespace rfb

#endif
