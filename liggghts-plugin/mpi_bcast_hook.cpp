// Keeps our styles alive across `clear` in executables that host LIGGGHTS.
//
// Input::file() broadcasts every input line (MPI_CHAR, from rank 0) before executing it, on
// every rank. After `clear` the next such broadcast is the first thing that happens, so this
// wrapper (the MPI standard's profiling interface: our MPI_Bcast, the library's PMPI_Bcast)
// re-registers the styles in the new Modify before the next command runs. Linked into each
// executable (not into the shared library) so that it takes precedence over libmpi's symbol.
#include <mpi.h>

#include "style_registry.h"

extern "C" int MPI_Bcast(void* buffer, int count, MPI_Datatype datatype, int root, MPI_Comm comm)
{
    const int result = PMPI_Bcast(buffer, count, datatype, root, comm);
    if (datatype == MPI_CHAR) rfb::reregisterTrackedInstances();
    return result;
}
