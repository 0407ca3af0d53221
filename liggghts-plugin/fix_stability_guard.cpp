/* fix stability/guard */

#include "fix_stability_guard.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "StabilityLimits.h"
#include "argument_parser.h"
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_property_global.h"
#include "force.h"
#include "lmptype.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

const char *usage =
    "fix ID group stability/guard [every N] [kn K] [dtWarn R] [dtStop R] [overlapWarn F] [overlapStop F]";

// Defaults (doc/fix_stability_guard.txt; measured by validation/stability_map.py): warn at the
// paper's dt < T_d/10, where the restitution of single collisions starts to be off by more than
// 0.05; stop at velocity Verlet's limit for a chain of equal particles, dt/T_d = 1/(2 pi)
// (coupling/StabilityLimits.h; the coupled bed finished at 0.16 and blew apart at 0.175); warn
// at an overlap of 10 % of the diameter; stop at 20 % (runs that reached 0.13-0.14 finished,
// runs at 0.24 and 0.33 then failed with a voidage <= 0).
constexpr double kDefaultOverlapWarn = 0.1;
constexpr double kDefaultOverlapStop = 0.2;

std::string number(double value)
{
  char text[32];
  snprintf(text, sizeof(text), "%.4g", value);
  return text;
}

}  // namespace

FixStabilityGuard::FixStabilityGuard(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg),
      stiffness_(0.0),
      dtWarn_(rfb::kPaperTimeStepRatio),
      dtStop_(rfb::chainStableTimeStepRatio()),
      overlapWarn_(kDefaultOverlapWarn),
      overlapStop_(kDefaultOverlapStop),
      period_(0.0),
      ratio_(0.0),
      overlap_(0.0),
      largestOverlap_(0.0),
      warnedTimeStep_(false),
      warnedOverlap_(false)
{
  nevery = 100;
  rfb::ArgumentParser parser(error, "stability/guard", narg, arg, 3);
  while (!parser.done()) {
    const char *key = parser.keyword();
    if (strcmp(key, "every") == 0) nevery = static_cast<int>(parser.integer(key, usage, 1));
    else if (strcmp(key, "kn") == 0) stiffness_ = parser.positive(key, usage);
    else if (strcmp(key, "dtWarn") == 0) dtWarn_ = parser.positive(key, usage);
    else if (strcmp(key, "dtStop") == 0) dtStop_ = parser.positive(key, usage);
    else if (strcmp(key, "overlapWarn") == 0) overlapWarn_ = parser.positive(key, usage);
    else if (strcmp(key, "overlapStop") == 0) overlapStop_ = parser.positive(key, usage);
    else parser.fail(key, "is unknown (known: every kn dtWarn dtStop overlapWarn overlapStop)");
  }
  if (dtWarn_ > dtStop_) parser.fail("dtWarn", "must not exceed dtStop (" + number(dtStop_) + ")");
  if (overlapWarn_ > overlapStop_)
    parser.fail("overlapWarn", "must not exceed overlapStop (" + number(overlapStop_) + ")");
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 0;
}

int FixStabilityGuard::setmask() { return END_OF_STEP; }

void FixStabilityGuard::init()
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "Fix stability/guard needs per-particle radius and mass (atom_style granular or sphere)");
  largestStiffness();  // a missing stiffness is an error at once, not at the first check
}

// The stiffest spring of any pair of types: the one that sets the shortest vibration period.
double FixStabilityGuard::largestStiffness()
{
  if (stiffness_ > 0.0) return stiffness_;
  const int types = atom->ntypes;
  FixPropertyGlobal *kn = static_cast<FixPropertyGlobal *>(
      modify->find_fix_property("kn", "property/global", "peratomtypepair", types, types, style, false));
  if (!kn)
    error->all(FLERR, "Fix stability/guard: no fix property/global kn peratomtypepair for all atom types "
                      "(the spring of pair gran model hooke/stiffness): define it first, or give the "
                      "stiffness with the keyword kn K (N/m)");
  double largest = 0.0;
  for (int i = 0; i < types; i++)
    for (int j = 0; j < types; j++) largest = std::fmax(largest, kn->compute_array(i, j));
  if (!(largest > 0.0)) error->all(FLERR, "Fix stability/guard: fix property/global kn holds no positive stiffness");
  return largest;
}

void FixStabilityGuard::setup(int)
{
  checkTimeStep();
  checkOverlap();
}

void FixStabilityGuard::end_of_step()
{
  checkTimeStep();
  checkOverlap();
}

void FixStabilityGuard::checkTimeStep()
{
  // the lightest particle on the stiffest spring: the shortest T_d of eq. 17
  double lightest = INFINITY;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) lightest = std::fmin(lightest, atom->rmass[i]);
  double global = INFINITY;
  MPI_Allreduce(&lightest, &global, 1, MPI_DOUBLE, MPI_MIN, world);
  if (!std::isfinite(global)) {  // no particles yet (before an insertion)
    period_ = ratio_ = 0.0;
    return;
  }
  const double stiffness = largestStiffness();
  period_ = 2.0 * M_PI * std::sqrt(global / stiffness);
  ratio_ = rfb::timeStepRatio(update->dt, global, stiffness);
  const std::string what = "the DEM time step " + number(update->dt) + " s is " + number(ratio_) +
                           " of the vibration period T_d = 2 pi sqrt(m/k_n) = " + number(period_) +
                           " s (paper eq. 17; lightest particle " + number(global) + " kg, k_n " +
                           number(stiffness) + " N/m)";
  if (ratio_ > dtStop_)
    error->all(FLERR, ("Fix stability/guard: " + what + ", above dtStop " + number(dtStop_) +
                       " (velocity Verlet does not stay bounded on a packed bed there): lower the timestep "
                       "(demTimeStep of cfdDemFoam) below " + number(dtStop_ * period_) + " s")
                          .c_str());
  if (ratio_ > dtWarn_ && !warnedTimeStep_) {
    warnedTimeStep_ = true;
    if (comm->me == 0) error->warning(FLERR, ("Fix stability/guard: " + what + ", above dtWarn " + number(dtWarn_) +
                           " (the paper's dt < T_d/10): contacts lose accuracy; a timestep below " +
                           number(dtWarn_ * period_) + " s keeps it")
                              .c_str());
  }
}

void FixStabilityGuard::checkOverlap()
{
  Pair *pair = force->pair;
  NeighList *list = pair ? pair->list : nullptr;
  if (!list || !list->ilist) return;  // no pair style (walls only) or no list built yet
  // the deepest pair on this rank, and where it is
  struct {
    double value;
    int rank;
  } local = {0.0, comm->me}, deepest;
  double where[5] = {0.0, 0.0, 0.0, 0.0, 0.0};  // x y z, tag i, tag j
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    const int *neighbours = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = neighbours[jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double reach = radius[i] + radius[j];
      const double squared = dx * dx + dy * dy + dz * dz;
      if (squared >= reach * reach) continue;
      const double ratio = rfb::overlapRatio(radius[i], radius[j], std::sqrt(squared));
      if (ratio > local.value) {
        local.value = ratio;
        where[0] = x[i][0]; where[1] = x[i][1]; where[2] = x[i][2];
        where[3] = atom->tag[i]; where[4] = atom->tag[j];
      }
    }
  }
  MPI_Allreduce(&local, &deepest, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  overlap_ = deepest.value;
  largestOverlap_ = std::fmax(largestOverlap_, overlap_);
  const bool stop = overlap_ > overlapStop_;
  if (!stop && (overlap_ <= overlapWarn_ || warnedOverlap_)) return;
  MPI_Bcast(where, 5, MPI_DOUBLE, deepest.rank, world);
  const std::string what = "particles " + std::to_string(static_cast<long>(where[3])) + " and " +
                           std::to_string(static_cast<long>(where[4])) + " at (" + number(where[0]) + " " +
                           number(where[1]) + " " + number(where[2]) + ") overlap by " + number(overlap_) +
                           " of the smaller diameter at step " + std::to_string(static_cast<long>(update->ntimestep));
  if (stop)
    error->all(FLERR, ("Fix stability/guard: " + what + ", above overlapStop " + number(overlapStop_) +
                       ": the springs are too soft for the load (raise k_n at the same restitution) or the "
                       "time step too long for the speeds (lower the timestep)")
                          .c_str());
  warnedOverlap_ = true;
  if (comm->me == 0) error->warning(FLERR, ("Fix stability/guard: " + what + ", above overlapWarn " + number(overlapWarn_) +
                         " (reported once): contact forces and the packing lose accuracy; a stiffer k_n or "
                         "a shorter timestep reduces it")
                            .c_str());
}

double FixStabilityGuard::compute_vector(int n)
{
  switch (n) {
    case 0: return period_;
    case 1: return ratio_;
    case 2: return overlap_;
    default: return largestOverlap_;
  }
}
