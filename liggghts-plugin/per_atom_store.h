// A per-particle array kept by a fix property/atom (it migrates with the particles and, when
// asked, is written to restart files), created by our fixes in post_create().
#pragma once

#include <string>
#include <vector>

namespace LAMMPS_NS {
class Atom;
class Fix;
class Modify;
class FixPropertyAtom;
}

namespace rfb {

// The fix property/atom `id` with `defaults.size()` columns: found when it exists (after a
// restart or a second definition), created otherwise.
LAMMPS_NS::FixPropertyAtom* perAtomStore(LAMMPS_NS::Modify* modify, const std::string& id,
                                         const std::vector<double>& defaults, bool restart,
                                         const char* caller);

// The existing store, or nullptr.
LAMMPS_NS::FixPropertyAtom* findPerAtomStore(LAMMPS_NS::Modify* modify, const std::string& id, int columns,
                                             const char* caller);

// Registers `fix` for the atoms' grow callback after its stores, so that its grow_arrays()
// runs once they have moved and can re-point its array_atom at them (a dump reads array_atom
// itself, at any time). Called from post_create(), where the stores exist: Atom::add_callback
// is meant for constructors and there takes the slot after the last fix, so the index it
// stored is corrected to the fix's own. Undo with atom->delete_callback(fix->id, 0).
void growWithStore(LAMMPS_NS::Fix* fix, LAMMPS_NS::Atom* atom, LAMMPS_NS::Modify* modify);

}  // namespace rfb
