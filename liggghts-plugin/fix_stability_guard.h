/* fix stability/guard: stops a DEM run that is leaving the range where it is right, with a
   message that says what happened, where, and which setting to change, before the run blows up
   or silently goes wrong. Two checks (validation/stability_map.py measured where they matter):
     - the time step against the vibration period T_d of paper eq. 17 (at every run's set-up and
       at every check: masses change when particles are inserted), warned above the paper's
       dt < T_d/10, stopped above the integrator's limit;
     - the largest particle-particle overlap, as a fraction of the smaller diameter, every N
       steps: warned above one threshold, stopped above another. */

#ifdef FIX_CLASS
// Registered at run time by style_registry.cpp, not through style_fix.h.
#else

#ifndef LMP_FIX_STABILITY_GUARD_H
#define LMP_FIX_STABILITY_GUARD_H

#include "fix.h"

namespace LAMMPS_NS {

class FixStabilityGuard : public Fix {
 public:
  FixStabilityGuard(class LAMMPS *, int, char **);
  int setmask();
  void init();
  void setup(int);
  void end_of_step();
  double compute_vector(int);

 private:
  void checkTimeStep();
  void checkOverlap();
  double largestStiffness();

  double stiffness_;          // k_n given with the keyword kn; 0: read from fix property/global kn
  double dtWarn_, dtStop_;    // dt / T_d
  double overlapWarn_, overlapStop_;
  double period_, ratio_;     // T_d (s) and dt / T_d at the last check (0 without particles)
  double overlap_, largestOverlap_;  // at the last check, and since the fix was defined
  bool warnedTimeStep_, warnedOverlap_;
};

}  // namespace LAMMPS_NS

#endif
#endif
