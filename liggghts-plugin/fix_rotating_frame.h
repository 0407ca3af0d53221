/* fix rotating/frame: the simulation box is a frame turning at constant angular velocity.
   Adds the centrifugal and Coriolis terms by an exact free-flight drift (see
   doc/fix_rotating_frame.txt for the scheme) and, optionally, lab gravity as the frame sees it. */

#ifdef FIX_CLASS
// Registered at run time by style_registry.cpp, not through style_fix.h.
#else

#ifndef LMP_FIX_ROTATING_FRAME_H
#define LMP_FIX_ROTATING_FRAME_H

#include "fix.h"
#include "RotatingFrame.h"

namespace LAMMPS_NS {

class FixRotatingFrame : public Fix {
 public:
  FixRotatingFrame(class LAMMPS *, int, char **);
  int setmask();
  void init();
  void setup(int);
  void initial_integrate(int);
  void post_force(int);
  double compute_scalar();
  double compute_vector(int);
  void write_restart(FILE *);
  void restart(char *);
  void reset_dt();

  // For other fixes (spray/coating): the frame and how far it has turned since t = 0.
  const rfb::RotatingFrame &frame() const { return frame_; }
  double angle() const { return angle_; }
  rfb::Vector3 gravityInFrame() const;  // m/s^2, zero without the gravity keyword

 private:
  void checkIntegrator();
  void prepareStep();

  // Declared before frame_: the constructor's parse of frame_ fills them in.
  rfb::Vector3 labGravity_;   // G * unit(Gx Gy Gz), m/s^2
  bool hasGravity_;
  rfb::RotatingFrame frame_;
  rfb::FreeFlight flight_;
  double angle_;              // accumulated frame angle, rad
};

}  // namespace LAMMPS_NS

#endif
#endif
