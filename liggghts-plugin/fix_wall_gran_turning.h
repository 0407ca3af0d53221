/* fix wall/gran/turning: LIGGGHTS' granular wall (fix wall/gran, its contact models and history)
   on a primitive cylinder whose surface turns about the cylinder's axis at a given rate, with the
   wall velocity omega x r taken at the contact point. Used for the RFB's bag filter, at rest in
   the lab, in the rotating frame (cases/common/filter_wall.in): nothing moves, so nothing forces
   neighbour rebuilds, as the turned mesh did. Doc: liggghts-plugin/doc/fix_wall_gran_turning.txt.

   Why not wall/gran's own `shear` keyword, which turns a cylinder when its dim is not the axis:
   for a ycylinder, LIGGGHTS 3.8 builds the radial vector with its x and z components swapped
   (PRIMITIVE_WALL_DEFINITIONS::chooseCalcRadialDistance passes Cylinder<1>'s (z, x) pair as
   (dx, dz)), so the wall velocity there is neither tangential nor of the right size except at 45
   degrees; and it takes the velocity at the particle's centre, a/Rf beyond the surface (measured:
   docs/design.md#bag-filter-and-distributor). */
#ifdef FIX_CLASS
// registered by rfb::registerStyles (style_registry.cpp)
#else

#ifndef RFB_FIX_WALL_GRAN_TURNING_H
#define RFB_FIX_WALL_GRAN_TURNING_H

#include "fix_wall_gran.h"

namespace LAMMPS_NS {

class FixWallGranTurning : public FixWallGran {
 public:
  FixWallGranTurning(class LAMMPS *, int, char **);

  void init() override;

 protected:
  // wall/gran's contact loop over the primitive's neighbours, with the turning surface's velocity
  void post_force_primitive(int) override;

 private:
  int axis_;          // 0, 1, 2: the cylinder's axis x, y, z
  double omega_;      // rad/s about +axis (right-handed)
  double centre_[3];  // a point of the axis (its component along the axis unused)
};

}  // namespace LAMMPS_NS

#endif
#endif
