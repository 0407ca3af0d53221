/* fix cfd/force */

#include "fix_cfd_force.h"

#include <cstring>
#include <string>

#include "atom.h"
#include "error.h"
#include "fix_property_atom.h"
#include "modify.h"
#include "per_atom_store.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixCfdForce::FixCfdForce(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg), property_(nullptr)
{
  if (narg != 3)
    error->all(FLERR, "Illegal fix cfd/force command: it takes no keyword (usage: fix ID group cfd/force)");
  // cfdDemFoam gives every particle its gas force and takes the reaction from all of them: a
  // group, or a second such fix, would lose momentum the gas still counts.
  if (igroup != 0)
    error->all(FLERR, "Illegal fix cfd/force command: group-ID must be all (the gas acts on every particle)");
  Fix *other = modify->find_fix_style("cfd/force", 0);
  if (other && strcmp(other->id, id) != 0)
    error->all(FLERR, ("Illegal fix cfd/force command: fix " + std::string(other->id) +
                       " is already the cfd/force fix; only one is allowed").c_str());
  propertyId_ = std::string(id) + "_force";
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;
  peratom_flag = 1;
  size_peratom_cols = 3;
  peratom_freq = 1;
}

void FixCfdForce::post_create()
{
  property_ = rfb::perAtomStore(modify, propertyId_, {0.0, 0.0, 0.0}, false, style);
}

int FixCfdForce::setmask() { return POST_FORCE; }

void FixCfdForce::init()
{
  property_ = rfb::findPerAtomStore(modify, propertyId_, 3, style);
  if (!property_) error->all(FLERR, ("Fix cfd/force: its per-particle store (fix " + propertyId_ + ") was deleted").c_str());
}

double **FixCfdForce::forces()
{
  array_atom = property_->array_atom;
  return array_atom;
}

void FixCfdForce::setup(int vflag) { post_force(vflag); }

void FixCfdForce::post_force(int)
{
  double **force = forces();
  double **f = atom->f;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) {
      f[i][0] += force[i][0];
      f[i][1] += force[i][1];
      f[i][2] += force[i][2];
    }
}

double FixCfdForce::compute_vector(int n)
{
  double **force = forces();
  double local = 0.0, total = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) local += force[i][n];
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  return total;
}
