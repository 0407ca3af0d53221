/* pair_style gran in liggghts-rfb: see pair_gran_paper.h and doc/pair_gran_paper.txt.

   Per neighbour pair in contact (centres closer than the radii's sum), in the stock style's order
   of operations, so that every sum rounds the same way:
     normal:     F_n = -gamma_n v_n + k_n delta_n                           (paper eqs. 9, 12)
     tangential: s += v_t dt, turned into the tangent plane; F_t = -k_t s - gamma_t v_t, or, where
                 |k_t s| > mu |F_n|, F_t = -mu |F_n| s / |s| and s = -F_t / k_t   (eqs. 10, 11)
     torques:    -(r_i - delta_n / 2) n x F_t on i, -(r_j - delta_n / 2) n x F_t on j
   A pair within the contact distance factor but not touching has its shear history zeroed, as the
   stock model's surfacesClose does. */

#include "pair_gran_paper.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "atom.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace {

// The contact flags of the stock models (LIGGGHTS' contact_model_constants.h, which cannot be
// included: it needs style headers Debian does not install): bit 0 set by the normal model, bit 2
// by the tangential one, for the contact history's bookkeeping at neighbour-list builds.
constexpr int CONTACT_NORMAL_MODEL = 1 << 0;
constexpr int CONTACT_TANGENTIAL_MODEL = 1 << 2;

const char *usage = "pair_style gran ... [kernel paper|stock] [lists fast|stock]; the paper's kernel runs for model "
                    "hooke/stiffness tangential history [absolute_damping on|off] [tangential_damping on|off] "
                    "[limitForce on|off]";

}  // namespace

PairGranPaper::PairGranPaper(LAMMPS *lmp)
    : PairGranProxy(lmp), paperLaw_(false), kernelPaper_(true), fastLists_(true), absoluteDamping_(false), tangentialDamping_(true),
      limitForce_(false), kn_(nullptr), kt_(nullptr), gammaN_(nullptr), gammaT_(nullptr), friction_(nullptr),
      shearOffset_(-1), fastCalls_(0), stockCalls_(0)
{
}

void PairGranPaper::settings(int narg, char **arg)
{
  // Our keywords, `kernel paper|stock` and `lists fast|stock`, are taken out; the rest goes to the
  // stock style, which checks it as usual. The specialised loop runs for the paper's law only: the
  // stock style's words for it and at most its three switches of that law; any other model is the
  // stock style's.
  std::vector<char *> rest;
  kernelPaper_ = true;
  fastLists_ = true;
  for (int k = 0; k < narg; k++) {
    const bool kernel = strcmp(arg[k], "kernel") == 0, lists = strcmp(arg[k], "lists") == 0;
    if (kernel || lists) {
      const char *fast = kernel ? "paper" : "fast";
      if (k + 1 >= narg)
        error->all(FLERR, (std::string("Illegal pair_style gran command: keyword '") + arg[k] +
                           "' is missing a value (usage: " + usage + ")").c_str());
      bool &flag = kernel ? kernelPaper_ : fastLists_;
      if (strcmp(arg[k + 1], fast) == 0) flag = true;
      else if (strcmp(arg[k + 1], "stock") == 0) flag = false;
      else
        error->all(FLERR, (std::string("Illegal pair_style gran command: keyword '") + arg[k] + "' expects " + fast +
                           " or stock, got '" + arg[k + 1] + "' (usage: " + usage + ")").c_str());
      k++;
      continue;
    }
    rest.push_back(arg[k]);
  }
  const int n = static_cast<int>(rest.size());
  paperLaw_ = n >= 4 && strcmp(rest[0], "model") == 0 && strcmp(rest[1], "hooke/stiffness") == 0 &&
              strcmp(rest[2], "tangential") == 0 && strcmp(rest[3], "history") == 0 && n % 2 == 0;
  absoluteDamping_ = false;
  tangentialDamping_ = true;
  limitForce_ = false;
  for (int k = 4; paperLaw_ && k + 1 < n; k += 2) {
    const bool on = strcmp(rest[k + 1], "on") == 0, off = strcmp(rest[k + 1], "off") == 0;
    if (!on && !off) paperLaw_ = false;
    else if (strcmp(rest[k], "absolute_damping") == 0) absoluteDamping_ = on;
    else if (strcmp(rest[k], "tangential_damping") == 0) tangentialDamping_ = on;
    else if (strcmp(rest[k], "limitForce") == 0) limitForce_ = on;
    else paperLaw_ = false;  // any other switch (energy, heating, ...): the stock loop computes it
  }
  kn_ = nullptr;  // set by init_granular for the paper's law
  PairGranProxy::settings(n, rest.data());
}

void PairGranPaper::init_granular()
{
  PairGranProxy::init_granular();
  // after read_restart without a new pair_style command settings() has not run: the law is not
  // known here, and the stock loop computes it
  if (!paperLaw_ || !kernelPaper_) {
    kn_ = nullptr;
    return;
  }
  // The very matrices the stock model reads (force->registry), so the coefficients are its own.
  const char *caller = "pair gran (liggghts-rfb's paper kernel)";
  kn_ = force->registry.getMatrixProperty("k_n", caller)->data;
  kt_ = force->registry.getMatrixProperty("k_t", caller)->data;
  gammaN_ = force->registry.getMatrixProperty(absoluteDamping_ ? "gamman_abs" : "gamman", caller)->data;
  gammaT_ = force->registry.getMatrixProperty(absoluteDamping_ ? "gammat_abs" : "gammat", caller)->data;
  friction_ = force->registry.getMatrixProperty("coeffFrict", caller)->data;
  // the shear's place in a contact's history: the order in which the models added their values
  // (PairGran::add_history_value returns the count before it, so the index is the offset)
  shearOffset_ = -1;
  for (size_t k = 0; k < history_arg.size(); k++)
    if (history_arg[k].name == "shearx") shearOffset_ = static_cast<int>(k);
  if (shearOffset_ < 0 || shearOffset_ + 3 > dnum_pair())
    error->all(FLERR, "Pair gran, paper kernel: the tangential model registered no shear history (shearx)");
}

bool PairGranPaper::fastPathApplies(int eflag, int vflag, int addflag)
{
  // what the specialised loop does not do: leave it to the stock loop
  if (eflag || vflag || !computeflag()) return false;
  if (cpl() && addflag) return false;
  if (storeContactForces() || storeContactForcesStress() || storeSumDelta() || store_sum_normal_force()) return false;
  if (fr_pair() || freeze_group_bit() || energytrack_enable) return false;
  if (!listgranhistory || !atom->radius || !atom->omega || !atom->sphere_flag || atom->shapetype_flag) return false;
  if (modify->n_fixes_style("relax/contacts") || modify->n_fixes_style("insert/stream/predefined")) return false;
  if (!kn_) return false;
  return true;
}

void PairGranPaper::compute_force(int eflag, int vflag, int addflag)
{
  if (!fastPathApplies(eflag, vflag, addflag)) {
    stockCalls_++;
    PairGranProxy::compute_force(eflag, vflag, addflag);
    return;
  }
  fastCalls_++;
  evflag = vflag_fdotr = 0;
  computeFast();
}

void PairGranPaper::computeFast()
{
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius, *rmass = atom->rmass, *mass = atom->mass;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newtonPair = force->newton_pair;
  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firstFlag = listgranhistory->firstneigh;
  double **firstHistory = listgranhistory->firstdouble;
  const int stride = dnum();
  const bool updateHistory = computeflag() && shearupdate();
  const double dt = update->dt;
  const double cdf = neighbor->contactDistanceFactor;
  const double closeFactor = cdf * cdf;
  const double unit = force->nktv2p;
  const bool siUnits = unit == 1.0;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const double radi = radius[i];
    int *const flags = firstFlag[i];
    double *const history = firstHistory[i];
    const int *const jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const int itype = type[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = xi - x[j][0], dy = yi - x[j][1], dz = zi - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double radj = radius[j];
      const double radsum = radi + radj;
      double *const shear = &history[stride * jj + shearOffset_];
      if (!(rsq < radsum * radsum)) {
        if (rsq < closeFactor * radsum * radsum) {
          // near but apart: the normal model marks the pair, the tangential one forgets the shear
          flags[jj] |= CONTACT_NORMAL_MODEL;
          flags[jj] &= ~CONTACT_TANGENTIAL_MODEL;
          shear[0] = shear[1] = shear[2] = 0.0;
        }
        continue;
      }
      const int jtype = type[j];
      const double r = sqrt(rsq);
      const double rinv = 1.0 / r;
      const double enx = dx * rinv, eny = dy * rinv, enz = dz * rinv;

      // relative velocity at the contact point (surface model)
      const double vr1 = v[i][0] - v[j][0], vr2 = v[i][1] - v[j][1], vr3 = v[i][2] - v[j][2];
      const double vn = vr1 * enx + vr2 * eny + vr3 * enz;
      const double vt1 = vr1 - vn * enx, vt2 = vr2 - vn * eny, vt3 = vr3 - vn * enz;
      const double deltan = radsum - r;
      const double cri = radi - 0.5 * deltan, crj = radj - 0.5 * deltan;
      const double wr1 = (cri * omega[i][0] + crj * omega[j][0]) * rinv;
      const double wr2 = (cri * omega[i][1] + crj * omega[j][1]) * rinv;
      const double wr3 = (cri * omega[i][2] + crj * omega[j][2]) * rinv;
      const double vtr1 = vt1 - (dz * wr2 - dy * wr3);
      const double vtr2 = vt2 - (dx * wr3 - dz * wr1);
      const double vtr3 = vt3 - (dy * wr1 - dx * wr2);

      // normal force: spring and dashpot
      flags[jj] |= CONTACT_NORMAL_MODEL;
      // Divisions and square roots set the cost of a contact: none that the result does not need
      // (k / 1 is k to the bit in SI units; the reduced mass only without absolute damping).
      const double kn = siUnits ? kn_[itype][jtype] : kn_[itype][jtype] / unit;
      const double kt = siUnits ? kt_[itype][jtype] : kt_[itype][jtype] / unit;
      double gammaN = gammaN_[itype][jtype], gammaT = gammaT_[itype][jtype];
      if (!absoluteDamping_) {
        const double mi = rmass ? rmass[i] : mass[itype];
        const double mj = rmass ? rmass[j] : mass[jtype];
        const double meff = mi * mj / (mi + mj);
        gammaN = meff * gammaN;
        gammaT = meff * gammaT;
      }
      if (!tangentialDamping_) gammaT = 0.0;
      double Fn = -gammaN * vn + kn * deltan;
      if (limitForce_ && Fn < 0.0) Fn = 0.0;
      const double fni1 = Fn * enx, fni2 = Fn * eny, fni3 = Fn * enz;

      // tangential force: the shear spring with history, capped by Coulomb friction
      flags[jj] |= CONTACT_TANGENTIAL_MODEL;
      if (updateHistory) {
        shear[0] += vtr1 * dt;
        shear[1] += vtr2 * dt;
        shear[2] += vtr3 * dt;
        const double along = shear[0] * enx + shear[1] * eny + shear[2] * enz;
        shear[0] -= along * enx;
        shear[1] -= along * eny;
        shear[2] -= along * enz;
      }
      const double shearLength = sqrt(shear[0] * shear[0] + shear[1] * shear[1] + shear[2] * shear[2]);
      double Ft1 = -(kt * shear[0]), Ft2 = -(kt * shear[1]), Ft3 = -(kt * shear[2]);
      const double FtShear = kt * shearLength;
      const double FtFriction = friction_[itype][jtype] * fabs(Fn);
      if (FtShear > FtFriction) {
        if (shearLength != 0.0) {
          const double ratio = FtFriction / FtShear;
          Ft1 *= ratio;
          Ft2 *= ratio;
          Ft3 *= ratio;
          if (updateHistory) {
            shear[0] = -Ft1 / kt;
            shear[1] = -Ft2 / kt;
            shear[2] = -Ft3 / kt;
          }
        } else {
          Ft1 = Ft2 = Ft3 = 0.0;
        }
      } else {
        Ft1 -= gammaT * vtr1;
        Ft2 -= gammaT * vtr2;
        Ft3 -= gammaT * vtr3;
      }
      const double tor1 = eny * Ft3 - enz * Ft2;
      const double tor2 = enz * Ft1 - enx * Ft3;
      const double tor3 = enx * Ft2 - eny * Ft1;

      f[i][0] += fni1 + Ft1;
      f[i][1] += fni2 + Ft2;
      f[i][2] += fni3 + Ft3;
      torque[i][0] += -cri * tor1;
      torque[i][1] += -cri * tor2;
      torque[i][2] += -cri * tor3;
      if (newtonPair || j < nlocal) {
        f[j][0] += -fni1 + -Ft1;
        f[j][1] += -fni2 + -Ft2;
        f[j][2] += -fni3 + -Ft3;
        torque[j][0] += -crj * tor1;
        torque[j][1] += -crj * tor2;
        torque[j][2] += -crj * tor3;
      }
    }
  }
}
