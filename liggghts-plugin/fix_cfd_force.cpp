/* fix cfd/force */

#include "fix_cfd_force.h"

#include <cstring>
#include <string>

#include "AxialBasis.h"
#include "argument_parser.h"
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_property_atom.h"
#include "modify.h"
#include "per_atom_store.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr double kRestartTag = 4711.0;
}

FixCfdForce::FixCfdForce(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), property_(nullptr), growCallback_(false), restored_(false), axial_(false), axis_(), origin_(), held_(nullptr)
{
  rfb::ArgumentParser parser(error, "cfd/force", narg, arg, 3);
  bool originGiven = false;
  while (!parser.done()) {
    const char *key = parser.keyword();
    if (strcmp(key, "axis") == 0) {
      axis_ = {parser.number(key, "axis Ax Ay Az"), parser.number(key, "axis Ax Ay Az"), parser.number(key, "axis Ax Ay Az")};
      if (!(rfb::norm(axis_) > 0.0)) parser.fail(key, "has zero length");
      axial_ = true;
    } else if (strcmp(key, "origin") == 0) {
      origin_ = {parser.number(key, "origin X Y Z"), parser.number(key, "origin X Y Z"), parser.number(key, "origin X Y Z")};
      originGiven = true;
    } else {
      parser.fail(key, "is unknown (usage: fix ID all cfd/force [axis Ax Ay Az [origin X Y Z]])");
    }
  }
  if (originGiven && !axial_) parser.fail("origin", "needs axis (it places the axis the force is held about)");
  // cfdDemFoam gives every particle its gas force and takes the reaction from all of them: a
  // group, or a second such fix, would lose momentum the gas still counts.
  if (igroup != 0)
    error->all(FLERR, "Illegal fix cfd/force command: group-ID must be all (the gas acts on every particle)");
  Fix *other = modify->find_fix_style("cfd/force", 0);
  if (other && strcmp(other->id, id) != 0)
    error->all(FLERR, ("Illegal fix cfd/force command: fix " + std::string(other->id) +
                       " is already the cfd/force fix; only one is allowed").c_str());
  propertyId_ = std::string(id) + "_force";
  heldId_ = std::string(id) + "_held";
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;
  peratom_flag = 1;
  size_peratom_cols = 3;
  peratom_freq = 1;
  restart_global = 1;
}

void FixCfdForce::post_create()
{
  // Kept in restart files: a coupled run continued from a checkpoint (cfdDemFoam writes the
  // LIGGGHTS restart with the gas fields) applies over its first DEM steps the forces the gas
  // set last, as the run that wrote it would have. A bed without them starts with zero.
  // Columns: the force the solver set (applied from the next step on), the force added at the
  // last step (in atom->f when a restart was written).
  property_ = rfb::perAtomStore(modify, propertyId_, {0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, true, style);
  // with `axis`, the set force in its particle's basis, kept in restarts for the same reason
  if (axial_) held_ = rfb::perAtomStore(modify, heldId_, {0.0, 0.0, 0.0}, true, style);
  // A dump reads array_atom itself, at any time (before a first run, after the store moved):
  // registered after the store, so that its grow_arrays comes first.
  array_atom = property_->array_atom;
  rfb::growWithStore(this, atom, modify);
  growCallback_ = true;
}

FixCfdForce::~FixCfdForce()
{
  if (growCallback_) atom->delete_callback(id, 0);
}

// Found again: the store may have been unfixed since (init() then stops the next run).
void FixCfdForce::grow_arrays(int)
{
  property_ = rfb::findPerAtomStore(modify, propertyId_, 6, style);
  array_atom = property_ ? property_->array_atom : nullptr;
}

int FixCfdForce::setmask() { return POST_FORCE; }

void FixCfdForce::init()
{
  property_ = rfb::findPerAtomStore(modify, propertyId_, 6, style);
  if (!property_) error->all(FLERR, ("Fix cfd/force: its per-particle store (fix " + propertyId_ + ") was deleted").c_str());
  if (axial_) {
    held_ = rfb::findPerAtomStore(modify, heldId_, 3, style);
    if (!held_) error->all(FLERR, ("Fix cfd/force: its per-particle store (fix " + heldId_ + ") was deleted").c_str());
  }
}

void FixCfdForce::forcesSet()
{
  if (!axial_) return;
  double **force = forces();
  double **held = held_->array_atom;
  double **x = atom->x;
  const rfb::UnitAxis unit(axis_);  // made unit once, not per particle
  for (int i = 0; i < atom->nlocal; i++) {
    const rfb::AxialBasis basis(unit, origin_, {x[i][0], x[i][1], x[i][2]});
    const rfb::Vector3 c = basis.components({force[i][0], force[i][1], force[i][2]});
    held[i][0] = c.x; held[i][1] = c.y; held[i][2] = c.z;
  }
}

double **FixCfdForce::forces()
{
  array_atom = property_->array_atom;
  return array_atom;
}

// The set-up of the first run after a restart recomputes atom->f, which restart files do not
// keep; the first half-step of velocity Verlet then uses it. The run that wrote the restart had
// in atom->f the force of its last step, not the one the solver set after it: adding that one
// here continues the run as if it had not stopped (bit for bit where nothing else differs).
void FixCfdForce::setup(int)
{
  add(restored_ ? 3 : 0);
  restored_ = false;
}

void FixCfdForce::post_force(int) { add(0); }

// column 0: the force the solver set (with `axis` turned into the particle's basis where it is
// now); column 3: the force added at the last step (the set-up after a restart).
void FixCfdForce::add(int column)
{
  double **force = forces();
  double **f = atom->f;
  double **x = atom->x;
  const int *mask = atom->mask;
  const bool turn = axial_ && column == 0;
  double **held = turn ? held_->array_atom : nullptr;
  const rfb::UnitAxis unit(turn ? axis_ : rfb::Vector3{0, 0, 1});  // made unit once, not per particle
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) {
      double add[3] = {force[i][column], force[i][column + 1], force[i][column + 2]};
      if (turn) {
        const rfb::Vector3 v = rfb::AxialBasis(unit, origin_, {x[i][0], x[i][1], x[i][2]})
                                   .vector({held[i][0], held[i][1], held[i][2]});
        add[0] = v.x; add[1] = v.y; add[2] = v.z;
      }
      for (int k = 0; k < 3; k++) {
        f[i][k] += add[k];
        force[i][3 + k] = add[k];
      }
    }
}

void FixCfdForce::write_restart(FILE *fp)
{
  // one tag, so that a restart knows this fix held its forces (restart() sets restored_)
  if (comm->me == 0) {
    const double record[2] = {1.0, kRestartTag};
    const int size = 2 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(record, sizeof(double), 2, fp);
  }
}

void FixCfdForce::restart(char *buf)
{
  const double *record = reinterpret_cast<double *>(buf);
  if (static_cast<int>(record[0]) != 1 || record[1] != kRestartTag)
    error->all(FLERR, "Fix cfd/force: the restart file holds its state in another layout");
  restored_ = true;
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
