/* fix wall/gran/turning (fix_wall_gran_turning.h). The base class parses everything before the
   final `omega W` and owns the contact model, the primitive's neighbour list and the per-particle
   contact history; this class only runs the contact loop with the turning surface's velocity. */

#include "fix_wall_gran_turning.h"

#include <cstring>
#include <string>

#include "argument_parser.h"
#include "atom.h"
#include "contact_interface.h"
#include "error.h"
#include "fix_property_atom.h"
#include "force.h"
#include "granular_wall.h"
#include "lammps.h"
#include "neighbor.h"
#include "primitive_wall.h"

using namespace LAMMPS_NS;

namespace {

const char *usage =
    "fix ID group wall/gran/turning model ... primitive type T xcylinder|ycylinder|zcylinder R C1 C2 "
    "[wall/gran keywords] omega W";

// wall/gran's own arguments: all but the final `omega W`, which must be there.
int wallArgumentCount(LAMMPS *lmp, int narg, char **arg)
{
  if (narg < 5 || strcmp(arg[narg - 2], "omega") != 0)
    lmp->error->all(FLERR, (std::string("Illegal fix wall/gran/turning command: 'omega W' (rad/s about the "
                                        "cylinder's axis) must end it: ") + usage).c_str());
  return narg - 2;
}

}  // namespace

FixWallGranTurning::FixWallGranTurning(LAMMPS *lmp, int narg, char **arg)
    : FixWallGran(lmp, wallArgumentCount(lmp, narg, arg), arg), axis_(-1), omega_(0.0), centre_{0.0, 0.0, 0.0}
{
  rfb::ArgumentParser parser(error, "wall/gran/turning", narg, arg, narg - 2);
  parser.keyword();  // "omega", checked above
  omega_ = parser.number("omega", "omega W");

  // the cylinder: `primitive type T STYLE R C1 C2`; wall/gran has checked the words and numbers
  int k = 3;
  while (k < narg - 2 && strcmp(arg[k], "primitive") != 0) ++k;
  if (k >= narg - 2 || !primitiveWall_)
    error->all(FLERR, (std::string("Illegal fix wall/gran/turning command: keyword 'primitive' with a cylinder "
                                   "is required (a mesh turns with fix move/mesh): ") + usage).c_str());
  const char *style = arg[k + 3];
  if (strcmp(style, "xcylinder") == 0) axis_ = 0;
  else if (strcmp(style, "ycylinder") == 0) axis_ = 1;
  else if (strcmp(style, "zcylinder") == 0) axis_ = 2;
  else
    error->all(FLERR, (std::string("Illegal fix wall/gran/turning command: keyword 'primitive': '") + style +
                       "' is not a cylinder (xcylinder, ycylinder or zcylinder)").c_str());
  // C1, C2 are the centre's coordinates along (axis+1)%3 and (axis+2)%3 (for a ycylinder: z, then
  // x), the order in which LIGGGHTS' Cylinder<axis>::resolveContact reads them
  centre_[(axis_ + 1) % 3] = force->numeric(FLERR, arg[k + 5]);
  centre_[(axis_ + 2) % 3] = force->numeric(FLERR, arg[k + 6]);
  if (shear_)
    error->all(FLERR, "Illegal fix wall/gran/turning command: keyword 'shear' cannot be combined with 'omega'");
}

void FixWallGranTurning::init()
{
  FixWallGran::init();
  // the loop below is wall/gran's for spheres and single contacts
  if (atom->superquadric_flag || atom->shapetype_flag)
    error->all(FLERR, "fix wall/gran/turning: only spherical particles (atom_style granular)");
  if (fix_store_multicontact_data_)
    error->all(FLERR, "fix wall/gran/turning: the multicontact surface model is not supported");
}

void FixWallGranTurning::post_force_primitive(int)
{
  const int *mask = atom->mask;
  const double *radius = atom->radius;
  const double contactFactor = neighbor->contactDistanceFactor - 1.0;
  double **history = (dnum() > 0) ? fix_history_primitive_->array_atom : nullptr;

  LIGGGHTS::ContactModels::SurfacesIntersectData sidata;
  sidata.is_wall = true;

  int *neighbours;
  const int n = primitiveWall_->getNeighbors(neighbours);
  for (int k = 0; k < n; ++k) {
    const int i = neighbours[k];
    if (!(mask[i] & groupbit)) continue;
    sidata.radi = radius_ ? radius_[i] : r0_;
    double delta[3] = {0.0, 0.0, 0.0};  // from the centre to the nearest point of the surface
    const double gap = primitiveWall_->resolveContact(x_[i], sidata.radi, delta);
    if (gap > cutneighmax_) continue;
    if (gap > 0.0 && gap >= contactFactor * radius[i]) {
      if (history) for (int h = 0; h < dnum_; ++h) history[i][h] = 0.0;
      continue;
    }
    // the surface's velocity where the particle touches it: omega e_axis x (point - axis)
    double arm[3];
    for (int c = 0; c < 3; ++c) arm[c] = (c == axis_) ? 0.0 : x_[i][c] + delta[c] - centre_[c];
    const int a1 = (axis_ + 1) % 3, a2 = (axis_ + 2) % 3;
    double wallVelocity[3] = {0.0, 0.0, 0.0};
    wallVelocity[a1] = -omega_ * arm[a2];
    wallVelocity[a2] = omega_ * arm[a1];

    sidata.i = i;
    sidata.contact_history = history ? history[i] : nullptr;
    sidata.deltan = -gap;
    for (int c = 0; c < 3; ++c) sidata.delta[c] = -delta[c];
    impl->compute_force(this, sidata, gap <= 0.0, wallVelocity);
  }
}
