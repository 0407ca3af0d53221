#include "per_atom_store.h"

#include <sstream>

#include "atom.h"
#include "fix.h"
#include "fix_property_atom.h"
#include "modify.h"

namespace rfb {

LAMMPS_NS::FixPropertyAtom* findPerAtomStore(LAMMPS_NS::Modify* modify, const std::string& id, int columns,
                                             const char* caller)
{
    return static_cast<LAMMPS_NS::FixPropertyAtom*>(
        modify->find_fix_property(id.c_str(), "property/atom", "vector", columns, 0, caller, false));
}

LAMMPS_NS::FixPropertyAtom* perAtomStore(LAMMPS_NS::Modify* modify, const std::string& id,
                                         const std::vector<double>& defaults, bool restart, const char* caller)
{
    const int columns = static_cast<int>(defaults.size());
    if (LAMMPS_NS::FixPropertyAtom* existing = findPerAtomStore(modify, id, columns, caller)) return existing;
    // fix ID all property/atom NAME vector RESTART COMM_GHOST COMM_GHOST_REVERSE DEFAULTS...
    std::vector<std::string> words = {id, "all", "property/atom", id, "vector", restart ? "yes" : "no", "no", "no"};
    for (double value : defaults) {
        std::ostringstream s;
        s.precision(17);
        s << value;
        words.push_back(s.str());
    }
    std::vector<char*> arg;
    for (auto& w : words) arg.push_back(&w[0]);
    return modify->add_fix_property_atom(static_cast<int>(arg.size()), arg.data(), caller);
}

void growWithStore(LAMMPS_NS::Fix* fix, LAMMPS_NS::Atom* atom, LAMMPS_NS::Modify* modify)
{
    atom->add_callback(0);  // appends one entry to extra_grow
    atom->extra_grow[atom->nextra_grow - 1] = modify->find_fix(fix->id);
}

}  // namespace rfb
