// liggghts-rfb: /usr/bin/liggghts with the styles of this plugin.
// Same command line (-in -var -log -screen -echo ...), same behaviour otherwise.
#include <mpi.h>

#include <cstdio>

#include "input.h"
#include "lammps.h"
#include "style_registry.h"

int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    rfb::trackInstance(lmp);
    lmp->input->file();
    rfb::untrackInstance(lmp);
    delete lmp;
    MPI_Barrier(MPI_COMM_WORLD);
    MPI_Finalize();
    return 0;
}
