/*---------------------------------------------------------------------------*\
Class
    Foam::DemCheckpoints

Description
    The particle half of a coupled checkpoint. At every time the gas fields
    are written (controlDict writeInterval), LIGGGHTS writes a restart file
    checkpoints/dem_<time>.restart beside them; once every rank has both on
    disk, the master writes checkpoints/dem_<time>.info (time, DEM step), which
    makes the checkpoint complete, and checkpoints/latest, which names it (each
    written whole and renamed: a kill leaves the previous complete one). A run started
    from a written time T > 0 (startFrom latestTime, or startTime T) reads the
    particles from checkpoints/dem_<T>.restart: the DEM script gets the LIGGGHTS
    variables resumed 1 and checkpoint <file> (else resumed 0, checkpoint none)
    and reads that file instead of its initial bed; the solver checks that the DEM
    step after the script is the checkpoint's. A start from T > 0 without that
    checkpoint stops: the particles would not belong to the fields.

    liggghtsCoeffs entries:
        checkpoint      yes;  // write the LIGGGHTS restart at every write time
        checkpointsKept 2;    // restart files kept (older ones are removed)
\*---------------------------------------------------------------------------*/
#ifndef DemCheckpoints_H
#define DemCheckpoints_H

#include "fvCFD.H"

namespace rfb
{
class LiggghtsHost;
}

namespace Foam
{

class DemCheckpoints
{
public:
    DemCheckpoints(const Time& time, const dictionary& liggghtsCoeffs);

    //- The restart to continue from ("" for a start at time 0)
    const fileName& resumeFile() const { return resumeFile_; }

    //- The DEM step a checkpoint's restart holds (its .info), -1 when unknown
    static label recordedStep(const fileName& restart);

    //- At a write time (after runTime.write()): the LIGGGHTS restart and the record
    void write(rfb::LiggghtsHost& host) const;

private:
    void prune() const;

    const Time& time_;
    bool enabled_;
    label kept_;
    fileName dir_;
    fileName resumeFile_;
};

} // namespace Foam

#endif
