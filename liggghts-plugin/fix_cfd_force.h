/* fix cfd/force: adds to each particle the fluid force the CFD solver set for it (N), held
   over the DEM steps of one coupling interval: constant in Cartesian components, or with
   `axis` constant in the particle's cylindrical basis about that axis, so that it turns with a
   particle travelling round it (coupling/AxialBasis.h says why). The solver writes the
   per-particle array (3 columns, dumpable as f_ID[1..3]) and then calls forcesSet(); without a
   solver the force is zero. The forces
   are kept in restart files, with the force of the step the restart was written at, so that a
   coupled run continued from a checkpoint goes on as if it had not stopped. */

#ifdef FIX_CLASS
// Registered at run time by style_registry.cpp, not through style_fix.h.
#else

#ifndef LMP_FIX_CFD_FORCE_H
#define LMP_FIX_CFD_FORCE_H

#include <string>

#include "Vector3.h"
#include "fix.h"

namespace LAMMPS_NS {

class FixCfdForce : public Fix {
 public:
  FixCfdForce(class LAMMPS *, int, char **);
  ~FixCfdForce();
  void post_create();
  void grow_arrays(int);
  int setmask();
  void init();
  void setup(int);
  void post_force(int);
  double compute_vector(int);
  void write_restart(FILE *);
  void restart(char *);

  // The per-particle force array (refreshed: it moves when atoms arrive).
  double **forces();
  // The solver has written forces(): with `axis`, each is taken into its particle's basis now,
  // at the positions it was computed for.
  void forcesSet();

 private:
  void add(int column);

  std::string propertyId_;
  class FixPropertyAtom *property_;
  bool growCallback_;  // registered with the atoms: array_atom follows the store when it moves
  bool restored_;  // read from a restart: the first set-up adds the force of the step it was written at
  bool axial_;     // `axis` given: the force is held in the particle's axial basis
  rfb::Vector3 axis_, origin_;
  std::string heldId_;
  class FixPropertyAtom *held_;  // with `axis`: (radial, tangential, axial) components of the set force
};

}  // namespace LAMMPS_NS

#endif
#endif
