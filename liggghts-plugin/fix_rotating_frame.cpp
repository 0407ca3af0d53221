/* fix rotating/frame
   Splitting per step (fix nve/sphere must come first in the input, on the same particles):
     nve/sphere initial_integrate: v += dt/2 f/m (kick), x += dt v (plain drift)
     this fix initial_integrate:   undo the plain drift, apply the exact free flight of the
                                   frame (centrifugal + Coriolis + lab gravity), turn spins
     forces (contacts, drag, ...)
     nve/sphere final_integrate:   v += dt/2 f/m (kick)
   Kick - exact drift - kick is Strang splitting: second order for the contact forces, exact
   for free flight (a particle with no real force follows its lab straight line). */

#include "fix_rotating_frame.h"

#include <cmath>
#include <cstring>
#include <string>

#include "argument_parser.h"
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "group.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

const char *usageOmega = "omega Wx Wy Wz";
const char *usageOrigin = "origin X Y Z";
const char *usageGravity = "gravity G Gx Gy Gz";

rfb::RotatingFrame parseFrame(Error *error, int narg, char **arg, rfb::Vector3 &gravity,
                              bool &hasGravity)
{
  if (narg < 4)
    error->all(FLERR, "Illegal fix rotating/frame command: expected 'fix ID group rotating/frame "
                      "omega Wx Wy Wz [origin X Y Z] [gravity G Gx Gy Gz] [centrifugal yes|no] "
                      "[coriolis yes|no]'");
  rfb::ArgumentParser parser(error, "rotating/frame", narg, arg, 3);
  rfb::Vector3 omega, origin;
  bool haveOmega = false, centrifugal = true, coriolis = true;
  hasGravity = false;
  while (!parser.done()) {
    const char *key = parser.keyword();
    if (strcmp(key, "omega") == 0) {
      omega.x = parser.number(key, usageOmega);
      omega.y = parser.number(key, usageOmega);
      omega.z = parser.number(key, usageOmega);
      haveOmega = true;
    } else if (strcmp(key, "origin") == 0) {
      origin.x = parser.number(key, usageOrigin);
      origin.y = parser.number(key, usageOrigin);
      origin.z = parser.number(key, usageOrigin);
    } else if (strcmp(key, "gravity") == 0) {
      const double magnitude = parser.number(key, usageGravity);
      if (magnitude < 0.0) parser.fail(key, "magnitude G must be >= 0");
      rfb::Vector3 direction;
      direction.x = parser.number(key, usageGravity);
      direction.y = parser.number(key, usageGravity);
      direction.z = parser.number(key, usageGravity);
      if (!(rfb::norm(direction) > 0.0)) parser.fail(key, "direction (Gx Gy Gz) has zero length");
      gravity = direction * (magnitude / rfb::norm(direction));
      hasGravity = true;
    } else if (strcmp(key, "centrifugal") == 0) {
      centrifugal = parser.yesNo(key, "centrifugal yes|no");
    } else if (strcmp(key, "coriolis") == 0) {
      coriolis = parser.yesNo(key, "coriolis yes|no");
    } else {
      parser.fail(key, "is unknown (known: omega origin gravity centrifugal coriolis)");
    }
  }
  if (!haveOmega) parser.fail("omega", "is required (usage: omega Wx Wy Wz, rad/s)");
  return rfb::RotatingFrame(omega, origin, centrifugal, coriolis);
}

}  // namespace

FixRotatingFrame::FixRotatingFrame(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg),
      frame_(parseFrame(lmp->error, narg, arg, labGravity_, hasGravity_)),
      flight_(frame_, lmp->update->dt),
      angle_(0.0)
{
  if (!atom->sphere_flag && !atom->radius_flag)
    error->all(FLERR, "Fix rotating/frame requires atom_style sphere or granular");
  restart_global = 1;
  time_depend = 1;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
}

int FixRotatingFrame::setmask()
{
  // Nothing to do in an inert frame without gravity: no hook, no cost.
  int mask = 0;
  if (frame_.rate() > 0.0) mask |= INITIAL_INTEGRATE;  // frame terms, accumulated angle
  if (hasGravity_ && !frame_.complete()) mask |= POST_FORCE;  // gravity as a force
  return mask;
}

void FixRotatingFrame::checkIntegrator()
{
  // The exact drift replaces nve/sphere's plain drift, so every particle of our group must be
  // integrated by a fix nve/sphere defined before us, and by no other integrator.
  const int self = modify->find_fix(id);
  int before = 0, after = 0, others = 0;
  std::string otherId;
  for (int i = 0; i < modify->nfix; i++) {
    if (i == self) continue;
    Fix *fix = modify->fix[i];
    const bool sphere = strncmp(fix->style, "nve/sphere", 10) == 0;
    if (sphere) (i < self ? before : after) |= fix->groupbit;
    else if (fix->time_integrate) { others |= fix->groupbit; otherId = fix->id; }
    if (strcmp(fix->style, "rotating/frame") == 0)
      error->all(FLERR, "Only one fix rotating/frame is allowed");
    if (strncmp(fix->style, "gravity", 7) == 0) {
      if (hasGravity_)
        error->all(FLERR, (std::string("Fix rotating/frame keyword 'gravity' cannot be used together "
                                       "with fix gravity (fix ") + fix->id + "): use one of them").c_str());
      if (frame_.rate() > 0.0 && comm->me == 0)
        error->warning(FLERR, "Fix gravity in a rotating frame does not turn with the lab; use "
                              "the 'gravity' keyword of fix rotating/frame instead");
    }
  }
  if (frame_.rate() == 0.0) return;
  // flags: 1 = not integrated before us, 2 = an nve/sphere after us, 4 = another integrator
  int local = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    if (!(atom->mask[i] & before)) local |= 1;
    if (atom->mask[i] & after) local |= 2;
    if (atom->mask[i] & others) local |= 4;
  }
  int flags = 0;
  MPI_Allreduce(&local, &flags, 1, MPI_INT, MPI_BOR, world);
  if (flags & 4)
    error->all(FLERR, ("Fix rotating/frame works with fix nve/sphere only; fix " + otherId +
                       " also integrates some of its particles").c_str());
  if (flags & 2)
    error->all(FLERR, "Fix rotating/frame must be defined after the fix nve/sphere it corrects "
                      "(move the 'fix ... nve/sphere' line above it)");
  if (flags & 1)
    error->all(FLERR, "Fix rotating/frame needs fix nve/sphere on all its particles, defined before it");
}

void FixRotatingFrame::init()
{
  checkIntegrator();
  prepareStep();
}

void FixRotatingFrame::reset_dt() { prepareStep(); }

void FixRotatingFrame::prepareStep() { flight_ = rfb::FreeFlight(frame_, update->dt); }

void FixRotatingFrame::setup(int vflag)
{
  if (hasGravity_ && !frame_.complete()) post_force(vflag);
}

rfb::Vector3 FixRotatingFrame::gravityInFrame() const
{
  return hasGravity_ ? frame_.labToFrame(labGravity_, angle_) : rfb::Vector3{};
}

void FixRotatingFrame::initial_integrate(int)
{
  const double dt = update->dt;
  if (!frame_.inert()) {
    double **x = atom->x, **v = atom->v, **omega = atom->omega;
    const int *mask = atom->mask;
    const int nlocal = atom->nlocal;
    const bool gravityInDrift = hasGravity_ && frame_.complete();
    const rfb::Vector3 gravity = gravityInDrift ? gravityInFrame() : rfb::Vector3{};
    const bool turnSpins = frame_.coriolis() && omega;
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      rfb::Vector3 velocity{v[i][0], v[i][1], v[i][2]};
      // nve/sphere has just moved the particle by dt v; start again from where it was.
      rfb::Vector3 position{x[i][0] - dt * velocity.x, x[i][1] - dt * velocity.y,
                            x[i][2] - dt * velocity.z};
      flight_.advance(position, velocity, gravity);
      x[i][0] = position.x; x[i][1] = position.y; x[i][2] = position.z;
      v[i][0] = velocity.x; v[i][1] = velocity.y; v[i][2] = velocity.z;
      if (turnSpins) {
        const rfb::Vector3 spin = flight_.turnSpin({omega[i][0], omega[i][1], omega[i][2]});
        omega[i][0] = spin.x; omega[i][1] = spin.y; omega[i][2] = spin.z;
      }
    }
  }
  angle_ += frame_.rate() * dt;
}

void FixRotatingFrame::post_force(int)
{
  // Gravity as a force: only when it cannot ride in the exact drift (partial or inert frame).
  const rfb::Vector3 g = gravityInFrame();
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass ? rmass[i] : atom->mass[atom->type[i]];
    f[i][0] += m * g.x;
    f[i][1] += m * g.y;
    f[i][2] += m * g.z;
  }
}

double FixRotatingFrame::compute_scalar() { return angle_; }

double FixRotatingFrame::compute_vector(int n)
{
  if (n == 0) return angle_;
  const rfb::Vector3 g = gravityInFrame();
  return n == 1 ? g.x : (n == 2 ? g.y : g.z);
}

void FixRotatingFrame::write_restart(FILE *fp)
{
  // angle and rate: the rate lets a restart with a different omega be noticed.
  double state[2] = {angle_, frame_.rate()};
  if (comm->me == 0) {
    int size = sizeof(state);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(state, sizeof(double), 2, fp);
  }
}

void FixRotatingFrame::restart(char *buf)
{
  double state[2];
  memcpy(state, buf, sizeof(state));
  angle_ = state[0];
  if (state[1] != frame_.rate() && comm->me == 0)
    error->warning(FLERR, "Fix rotating/frame: restart file was written with a different |omega|; "
                          "continuing from its accumulated angle");
}
