// Registration of our LIGGGHTS styles in a LIGGGHTS instance.
//
// LIGGGHTS 3.8 has no public API to add a fix style: the table is the private
// Modify::fix_map. We reach it with the explicit-instantiation access idiom (standard C++:
// access checking does not apply to template arguments of an explicit instantiation).
// `clear` deletes Modify and builds a new one with a fresh table, so instances are tracked
// and re-registered (see mpi_bcast_hook.cpp for when).
#pragma once

namespace LAMMPS_NS {
class LAMMPS;
}

namespace rfb {

// Adds every style of this plugin to lmp's current style tables, and puts liggghts-rfb's
// Neighbor (neighbor_rfb.h) in place of the instance's own while that one has built nothing.
// Idempotent. Call it before the input's first neigh_modify: that command's settings are not
// carried over to the new Neighbor (the neighbor command's and the units' skin are).
void registerStyles(LAMMPS_NS::LAMMPS* lmp);

// True when lmp's current Modify knows our styles.
bool stylesRegistered(LAMMPS_NS::LAMMPS* lmp);

// Instances listed here get their styles back after each `clear`.
void trackInstance(LAMMPS_NS::LAMMPS* lmp);
void untrackInstance(LAMMPS_NS::LAMMPS* lmp);
void reregisterTrackedInstances();

// Names of the styles this plugin adds, for help output and tests.
const char* const* styleNames();

}  // namespace rfb
