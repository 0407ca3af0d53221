/* fix cfd/force: adds to each particle the fluid force the CFD solver set for it (N), held
   constant over the DEM steps of one coupling interval. The solver writes the per-particle
   array (3 columns, dumpable as f_ID[1..3]); without a solver the force is zero. The forces
   are kept in restart files, with the force of the step the restart was written at, so that a
   coupled run continued from a checkpoint goes on as if it had not stopped. */

#ifdef FIX_CLASS
// Registered at run time by style_registry.cpp, not through style_fix.h.
#else

#ifndef LMP_FIX_CFD_FORCE_H
#define LMP_FIX_CFD_FORCE_H

#include <string>

#include "fix.h"

namespace LAMMPS_NS {

class FixCfdForce : public Fix {
 public:
  FixCfdForce(class LAMMPS *, int, char **);
  void post_create();
  int setmask();
  void init();
  void setup(int);
  void post_force(int);
  double compute_vector(int);
  void write_restart(FILE *);
  void restart(char *);

  // The per-particle force array (refreshed: it moves when atoms arrive).
  double **forces();

 private:
  void add(int column);

  std::string propertyId_;
  class FixPropertyAtom *property_;
  bool restored_;  // read from a restart: the first set-up adds the force of the step it was written at
};

}  // namespace LAMMPS_NS

#endif
#endif
