// A per-particle array kept by a fix property/atom (it migrates with the particles and, when
// asked, is written to restart files), created by our fixes in post_create().
#pragma once

#include <string>
#include <vector>

namespace LAMMPS_NS {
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

}  // namespace rfb
