/* fix spray/coating
   Zone: a cone given in the lab (paper Fig. 4); with `frame` it is turned into the rotating
   frame every step. Models:
     residence  C_m += 1 per DEM step with the centre in the zone (the paper's, eq. 19)
     flux R     R dt kg per step shared by the particles in the zone in proportion to their
                projected area pi r^2 (sprayed = deposited + overspray, to round-off)
     shadow R N R dt kg per step carried by N rays from the apex; a ray feeds only the first
                particle it meets, so particles hidden behind others stay dry */

#include "fix_spray_coating.h"

#include <mpi.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <limits>
#include <vector>

#include "argument_parser.h"
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_property_atom.h"
#include "fix_rotating_frame.h"
#include "modify.h"
#include "neighbor.h"
#include "output.h"
#include "per_atom_store.h"
#include "SeriesFile.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

const char *usageCone = "cone apex X Y Z axis Ax Ay Az height H halfangle DEG";

struct ConeInput {
  rfb::Vector3 apex, axis;
  double height = 0.0, halfAngleDegrees = 0.0;
};

// The cone keywords: all four are required, in any order, right after `cone`.
ConeInput parseCone(rfb::ArgumentParser &parser)
{
  ConeInput cone;
  bool seen[4] = {false, false, false, false};
  const char *names[4] = {"apex", "axis", "height", "halfangle"};
  while (!parser.done()) {
    const char *key = parser.peek();
    int which = -1;
    for (int k = 0; k < 4; k++)
      if (strcmp(key, names[k]) == 0) which = k;
    if (which < 0) break;
    parser.keyword();
    if (which == 0) {
      cone.apex = {parser.number(key, "apex X Y Z"), parser.number(key, "apex X Y Z"),
                   parser.number(key, "apex X Y Z")};
    } else if (which == 1) {
      cone.axis = {parser.number(key, "axis Ax Ay Az"), parser.number(key, "axis Ax Ay Az"),
                   parser.number(key, "axis Ax Ay Az")};
      if (!(rfb::norm(cone.axis) > 0.0)) parser.fail(key, "has zero length");
    } else if (which == 2) {
      cone.height = parser.positive(key, "height H (m)");
    } else {
      cone.halfAngleDegrees = parser.number(key, "halfangle DEG, 0 < DEG < 90");
      if (!(cone.halfAngleDegrees > 0.0 && cone.halfAngleDegrees < 90.0))
        parser.fail(key, "must be in (0, 90) degrees");
    }
    seen[which] = true;
  }
  for (int k = 0; k < 4; k++)
    if (!seen[k]) parser.fail(names[k], std::string("is required after 'cone' (usage: ") + usageCone + ")");
  return cone;
}

// The fix's global restart record: a tag, the number of values, then the values.
constexpr double kRestartTag = 7302.0;
constexpr int kRestartValues = 6;

}  // namespace

FixSprayCoating::FixSprayCoating(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg),
      cone_({0, 0, 0}, {0, 0, 1}, 1.0, 0.5),
      model_(RESIDENCE), sprayRate_(0.0), rays_(0), frame_(nullptr), property_(nullptr), growCallback_(false),
      file_(nullptr), fileEvery_(0), fileOpened_(false), restoredFromRestart_(false), sprayedMass_(0.0), oversprayMass_(0.0),
      statisticsStep_(-1), start_(0.0), startAnnounced_(false),
      skipRequested_(true), skipActive_(false), candidatesValid_(false), candidatesBuild_(-1),
      candidatesNlocal_(-1), candidatesAngle_(0.0), coneReach_(0.0), coneBudget_(0.0), margin_(0.0),
      reduceEvery_(32), pendingSteps_(0), seconds_(0.0), stepsCounted_(0), fullPasses_(0), tested_(0)
{
  clock_ = update->get_cur_time();
  if (!atom->radius_flag)
    error->all(FLERR, "Fix spray/coating requires atom_style sphere or granular");
  parse(narg, arg);
  for (double &s : statistics_) s = 0.0;
  propertyId_ = std::string(id) + "_coating";

  restart_global = 1;
  vector_flag = 1;
  size_vector = NOUTPUT;
  global_freq = 1;
  extvector = 0;
  peratom_flag = 1;
  size_peratom_cols = NCOLUMNS;
  peratom_freq = 1;
  nevery = 1;
  time_depend = 1;
}

void FixSprayCoating::openFile()
{
  // Rank 0 opens; every rank learns the outcome so that the error is collective and printed
  // (error->one aborts before a piped stdout is flushed).
  int problem = 0;
  std::string reason;
  // A fix restored from a restart file continues the series of the run that wrote it.
  const bool append = restoredFromRestart_;
  if (comm->me == 0) {
    // A restart from an earlier checkpoint than the file's last row: the rows after it are
    // recomputed by this run, so they are dropped first (else they would appear twice).
    if (append && !rfb::trimSeriesAfter(fileName_, static_cast<double>(update->ntimestep), reason)) problem = 1;
    file_ = problem ? nullptr : fopen(fileName_.c_str(), append ? "a" : "w");
    if (!file_) {
      problem = 1;
      if (reason.empty()) reason = strerror(errno);
    } else if (!append || (fseek(file_, 0, SEEK_END) == 0 && ftell(file_) == 0)) {
      fprintf(file_, "step,time,meanCoating,stdCoating,Cv,uncoatedFraction,meanCirculationTime,"
                     "entries,inZone,depositedTotal,sprayedTotal,oversprayTotal\n");
      fflush(file_);
    }
  }
  MPI_Bcast(&problem, 1, MPI_INT, 0, world);
  fileOpened_ = true;
  if (problem)
    error->all(FLERR, ("Illegal fix spray/coating command: keyword 'file': cannot open '" + fileName_ +
                       "' for writing" + (reason.empty() ? "" : ": " + reason)).c_str());
}

FixSprayCoating::~FixSprayCoating()
{
  if (growCallback_) atom->delete_callback(id, 0);
  if (file_) fclose(file_);
}

void FixSprayCoating::parse(int narg, char **arg)
{
  rfb::ArgumentParser parser(error, "spray/coating", narg, arg, 3);
  if (narg < 4 || strcmp(arg[3], "cone") != 0)
    error->all(FLERR, (std::string("Illegal fix spray/coating command: expected 'cone' first (usage: "
                                   "fix ID group spray/coating ") + usageCone +
                       " [frame FRAME-ID] [model residence | model flux RATE | model shadow RATE NRAYS]"
                       " [start T] [clock T0] [file FILE every N] [skip yes|no] [reduce N])").c_str());
  parser.keyword();
  const ConeInput cone = parseCone(parser);
  try {
    cone_ = rfb::SprayCone(cone.apex, cone.axis, cone.height, cone.halfAngleDegrees * M_PI / 180.0);
  } catch (const std::exception &e) {
    parser.fail("cone", e.what());
  }
  while (!parser.done()) {
    const char *key = parser.keyword();
    if (strcmp(key, "frame") == 0) {
      frameId_ = parser.word(key, "frame FRAME-ID (ID of a fix rotating/frame)");
    } else if (strcmp(key, "model") == 0) {
      const std::string name = parser.word(key, "model residence | flux RATE | shadow RATE NRAYS");
      if (name == "residence") {
        model_ = RESIDENCE;
      } else if (name == "flux") {
        model_ = FLUX;
        sprayRate_ = parser.positive(key, "model flux RATE (kg/s)");
      } else if (name == "shadow") {
        model_ = SHADOW;
        sprayRate_ = parser.positive(key, "model shadow RATE NRAYS");
        rays_ = static_cast<int>(parser.integer(key, "model shadow RATE NRAYS", 1));
        if (rays_ > 10000000) parser.fail(key, "NRAYS must be <= 10000000");
      } else {
        parser.fail(key, "expects residence, flux or shadow, got '" + name + "'");
      }
    } else if (strcmp(key, "start") == 0) {
      // the spray is opened once the bed is fluidized, not while the gas ramps up
      start_ = parser.number(key, "start T (s, on the fix's clock: the time column of its file)");
      if (start_ < 0.0) parser.fail(key, "must be >= 0 (s)");
    } else if (strcmp(key, "clock") == 0) {
      // LIGGGHTS 3.8 does not keep the simulation time in restart files: after read_restart it
      // is step x dt, wrong by the ratio of the time steps when the run's dt is not the one the
      // restart was made with (the spray of a coupled run at --dem-dt 3e-5 from a bed spun up at
      // 1.5e-5 opened at once). The caller, who knows the bed's time, gives it here.
      clock_ = parser.number(key, "clock T0 (s: the fix's clock when it is defined)");
      if (clock_ < 0.0) parser.fail(key, "must be >= 0 (s)");
    } else if (strcmp(key, "file") == 0) {
      fileName_ = parser.word(key, "file FILE every N");
      const char *every = parser.word(key, "file FILE every N");
      if (strcmp(every, "every") != 0)
        parser.fail(key, std::string("expects 'every N' after the file name, got '") + every + "'");
      fileEvery_ = static_cast<int>(parser.integer("every", "file FILE every N", 1));
    } else if (strcmp(key, "skip") == 0) {
      const std::string value = parser.word(key, "skip yes|no");
      if (value != "yes" && value != "no") parser.fail(key, "expects yes or no, got '" + value + "'");
      skipRequested_ = value == "yes";
    } else if (strcmp(key, "reduce") == 0) {
      reduceEvery_ = static_cast<int>(parser.integer(key, "reduce N (steps per global area sum of the flux model)", 1));
      if (reduceEvery_ > kMaxReduceEvery) parser.fail(key, "N must be <= 64");
    } else {
      parser.fail(key, "is unknown (known after the cone: frame model start clock file skip reduce)");
    }
  }
  if (model_ == SHADOW) shadow_.reset(new rfb::SprayShadow(cone_, rays_));
}

void FixSprayCoating::post_create()
{
  // Per-particle state lives in a fix property/atom: it migrates with the particles and is
  // kept in restart files. Columns: C_m, passes, time in zone, last exit (-1: never), in zone.
  property_ = rfb::perAtomStore(modify, propertyId_, {0.0, 0.0, 0.0, -1.0, 0.0}, true, style);
  // A dump reads array_atom itself, at any time: before a first run (a run continued from a
  // checkpoint at its end time runs no step before its final dump) and after the store moved.
  // Registered after the store, so its grow_arrays comes first.
  array_atom = property_->array_atom;
  rfb::growWithStore(this, atom, modify);
  growCallback_ = true;
}

// Found again: the store may have been unfixed since (init() then stops the next run).
void FixSprayCoating::grow_arrays(int)
{
  property_ = rfb::findPerAtomStore(modify, propertyId_, NCOLUMNS, style);
  array_atom = property_ ? property_->array_atom : nullptr;
}

int FixSprayCoating::setmask()
{
  // pre_exchange: pending flux deposits are settled before particles change ranks or places
  return END_OF_STEP | (model_ == FLUX ? PRE_EXCHANGE : 0);
}

void FixSprayCoating::init()
{
  property_ = rfb::findPerAtomStore(modify, propertyId_, NCOLUMNS, style);
  if (!property_)
    error->all(FLERR, ("Fix spray/coating: its per-particle store (fix " + propertyId_ +
                       ") was deleted; do not unfix it").c_str());
  if (!fileName_.empty() && !fileOpened_) openFile();
  frame_ = nullptr;
  if (!frameId_.empty()) {
    const int index = modify->find_fix(frameId_.c_str());
    if (index < 0)
      error->all(FLERR, ("Illegal fix spray/coating command: keyword 'frame': no fix with ID '" +
                         frameId_ + "'").c_str());
    if (strcmp(modify->fix[index]->style, "rotating/frame") != 0)
      error->all(FLERR, ("Illegal fix spray/coating command: keyword 'frame': fix '" + frameId_ +
                         "' is " + modify->fix[index]->style + ", not rotating/frame").c_str());
    frame_ = static_cast<FixRotatingFrame *>(modify->fix[index]);
  }

  // The skip relies on LIGGGHTS' displacement check: with neigh_modify every 1 delay 0 check yes
  // (the cases' settings) no particle is more than half the skin from where it was at the last
  // build. Other settings give no such bound, and every step is a full pass.
  skipActive_ = skipRequested_ && neighbor->every == 1 && neighbor->delay == 0 && neighbor->dist_check;
  if (skipRequested_ && !skipActive_ && comm->me == 0) {
    const char *why = "fix spray/coating: skip off: neigh_modify is not 'every 1 delay 0 check yes', "
                      "so every step tests every particle\n";
    if (screen) fputs(why, screen);
    if (logfile) fputs(why, logfile);
  }
  coneReach_ = frame_ ? cone_.reachFromAxis(frame_->frame().origin(), frame_->frame().axis()) : 0.0;
  // The cone may turn this far (m) before a full pass: two diameters of the largest particle (a
  // trade: fewer full passes against more candidates; any value is exact).
  double rmax = 0.0, rmaxAll = 0.0;
  for (int i = 0; i < atom->nlocal; i++) rmax = std::max(rmax, atom->radius[i]);
  MPI_Allreduce(&rmax, &rmaxAll, 1, MPI_DOUBLE, MPI_MAX, world);
  coneBudget_ = rmaxAll > 0.0 ? 4.0 * rmaxAll : neighbor->skin;
  margin_ = neighbor->skin + coneBudget_;
  candidatesValid_ = false;
}

double **FixSprayCoating::coatingArray()
{
  array_atom = property_->array_atom;  // re-fetched: the store grows when atoms arrive
  return array_atom;
}

void FixSprayCoating::setup(int)
{
  coatingArray();
  statisticsStep_ = -1;
  // The candidates stay valid into a run with 'pre no' (the coupled cases run 10 steps at a
  // time): every change of the particles between runs that matters comes with a neighbour-list
  // build (pre yes, or the displacement check of the next step) or a new particle count.
}

// Our own clock: LIGGGHTS 3.8 does not keep the simulation time in restart files, and the
// exit times stored per particle must stay comparable across a restart.
double FixSprayCoating::now() const { return clock_; }

rfb::SprayCone FixSprayCoating::currentCone() const
{
  return frame_ ? cone_.inFrame(frame_->frame(), frame_->angle()) : cone_;
}

void FixSprayCoating::end_of_step()
{
  const double begin = MPI_Wtime();
  clock_ += update->dt;
  updateZone();
  statisticsStep_ = -1;
  // Output (thermo, dump, restart) reads C_m at this step: no deposit may be pending then.
  if (pendingSteps_ == reduceEvery_ || update->ntimestep == output->next) flushFlux();
  if (fileEvery_ > 0 && update->ntimestep % fileEvery_ == 0) writeRow();
  seconds_ += MPI_Wtime() - begin;
}

void FixSprayCoating::pre_exchange() { flushFlux(); }

void FixSprayCoating::post_run() { flushFlux(); }

bool FixSprayCoating::needFullPass() const
{
  if (!skipActive_ || !candidatesValid_) return true;
  if (neighbor->ncalls != candidatesBuild_ || atom->nlocal != candidatesNlocal_) return true;
  // Turning by a moves no point of the cone by more than a times its reach from the axis.
  return frame_ && std::fabs(frame_->angle() - candidatesAngle_) * coneReach_ > coneBudget_;
}

// One particle's end-of-step bookkeeping; returns whether it is in the zone.
bool FixSprayCoating::visit(int i, const rfb::SprayCone &cone, double t, double dt)
{
  double *row = array_atom[i];
  const double *xi = atom->x[i];
  const bool inside = cone.contains({xi[0], xi[1], xi[2]});
  const bool wasInside = row[IN_ZONE] != 0.0;
  if (inside && !wasInside) {
    row[PASSES] += 1.0;
    tallyLocal_.entry(row[LAST_EXIT], t);
  } else if (!inside && wasInside) {
    row[LAST_EXIT] = t;
  }
  if (inside != wasInside) row[IN_ZONE] = inside ? 1.0 : 0.0;
  if (!inside) return false;
  row[TIME_IN_ZONE] += dt;
  if (model_ == RESIDENCE) row[COATING] += 1.0;  // paper eq. 19: C_m in DEM steps
  return true;
}

void FixSprayCoating::updateZone()
{
  coatingArray();
  double **x = atom->x;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dt = update->dt, t = now();
  if (t < start_) return;  // spray off: nothing is counted, every particle is outside
  if (!startAnnounced_) {
    startAnnounced_ = true;
    if (comm->me == 0) {
      if (screen) fprintf(screen, "fix spray/coating: spray on at t = %.9g s (step " BIGINT_FORMAT ")\n", t, update->ntimestep);
      if (logfile) fprintf(logfile, "fix spray/coating: spray on at t = %.9g s (step " BIGINT_FORMAT ")\n", t, update->ntimestep);
    }
  }
  stepsCounted_++;
  const rfb::SprayCone cone = currentCone();
  std::vector<int> &inZone = inZoneScratch_;
  inZone.clear();
  if (needFullPass()) {
    // Every particle, and the list of those that can reach the cone before the next full pass.
    candidates_.clear();
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      if (visit(i, cone, t, dt)) inZone.push_back(i);
      if (skipActive_ && cone.withinDistance({x[i][0], x[i][1], x[i][2]}, margin_)) candidates_.push_back(i);
    }
    candidatesValid_ = skipActive_;
    candidatesBuild_ = neighbor->ncalls;
    candidatesNlocal_ = nlocal;
    candidatesAngle_ = frame_ ? frame_->angle() : 0.0;
    fullPasses_++;
    tested_ += nlocal;
  } else {
    // A particle off the list is farther than the skin plus the budget from the cone of the
    // last full pass: it has moved less than the skin and the cone less than the budget since,
    // so it is outside now, as it was then (its IN_ZONE is 0 and stays so).
    for (int i : candidates_)
      if (visit(i, cone, t, dt)) inZone.push_back(i);
    tested_ += static_cast<bigint>(candidates_.size());
  }
  if (model_ == FLUX) depositFlux(inZone);
  else if (model_ == SHADOW) depositShadow(cone);
}

void FixSprayCoating::depositFlux(const std::vector<int> &inZone)
{
  // This step's area on this rank, and a bit per particle in the zone; the masses are added at
  // the next flushFlux, once the areas of all ranks are known.
  const double *radius = atom->radius;
  if (static_cast<int>(pendingBits_.size()) < atom->nmax) pendingBits_.resize(atom->nmax, 0ULL);
  const int k = pendingSteps_;
  double areaLocal = 0.0;
  for (int i : inZone) {
    areaLocal += M_PI * radius[i] * radius[i];
    if (pendingBits_[i] == 0ULL) pendingTouched_.push_back(i);
    pendingBits_[i] |= 1ULL << k;
  }
  pendingArea_[k] = areaLocal;
  pendingMass_[k] = sprayRate_ * update->dt;
  pendingSteps_++;
}

void FixSprayCoating::flushFlux()
{
  // Collective: every rank has the same number of pending steps (one per step since the last).
  if (pendingSteps_ == 0) return;
  const int n = pendingSteps_;
  double area[kMaxReduceEvery];
  MPI_Allreduce(pendingArea_, area, n, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < n; k++) {
    sprayedMass_ += pendingMass_[k];
    if (area[k] == 0.0) oversprayMass_ += pendingMass_[k];
  }
  double **state = coatingArray();
  const double *radius = atom->radius;
  for (int i : pendingTouched_) {
    // step order, each step's share as a per-step deposit computes it: the same sums to the bit
    for (int k = 0; k < n; k++)
      if (pendingBits_[i] & (1ULL << k))
        state[i][COATING] += pendingMass_[k] * (M_PI * radius[i] * radius[i]) / area[k];
    pendingBits_[i] = 0ULL;
  }
  pendingTouched_.clear();
  pendingSteps_ = 0;
  statisticsStep_ = -1;
}

void FixSprayCoating::depositShadow(const rfb::SprayCone &cone)
{
  double **state = array_atom;
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  std::vector<rfb::Vector3> centres;
  std::vector<double> radii;
  std::vector<int> owner;
  for (int i = 0; i < atom->nlocal; i++)
    if ((mask[i] & groupbit) && state[i][IN_ZONE] != 0.0) {
      centres.push_back({x[i][0], x[i][1], x[i][2]});
      radii.push_back(radius[i]);
      owner.push_back(i);
    }
  const std::vector<rfb::SprayShadow::Hit> hits = shadow_->firstHits(cone, centres, radii);
  const int nrays = shadow_->rayCount();
  const double massPerRay = sprayRate_ * update->dt / nrays;
  sprayedMass_ += sprayRate_ * update->dt;

  // The nearest hit over all ranks wins each ray (MINLOC: ties go to the lower rank).
  struct DistanceRank { double distance; int rank; };
  std::vector<DistanceRank> local(nrays), global(nrays);
  const double none = std::numeric_limits<double>::max();
  for (int r = 0; r < nrays; r++)
    local[r] = {hits[r].particle >= 0 ? hits[r].distance : none, comm->me};
  if (comm->nprocs > 1)
    MPI_Allreduce(local.data(), global.data(), nrays, MPI_DOUBLE_INT, MPI_MINLOC, world);
  else
    global = local;
  // Count first, multiply once: a million small additions per step would cost round-off.
  std::vector<int> raysPerParticle(centres.size(), 0);
  long missed = 0;
  for (int r = 0; r < nrays; r++) {
    if (global[r].distance == none) missed++;
    else if (global[r].rank == comm->me) raysPerParticle[hits[r].particle]++;
  }
  oversprayMass_ += missed * massPerRay;
  for (size_t p = 0; p < centres.size(); p++)
    if (raysPerParticle[p]) state[owner[p]][COATING] += raysPerParticle[p] * massPerRay;
}

void FixSprayCoating::computeStatistics()
{
  flushFlux();  // collective, as the rest of this function
  if (statisticsStep_ == update->ntimestep) return;
  double **state = coatingArray();
  const int *mask = atom->mask;
  rfb::CoatingMoments moments;
  double deposited = 0.0;
  int inZone = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    moments.add(state[i][COATING]);
    deposited += state[i][COATING];
    if (state[i][IN_ZONE] != 0.0) inZone++;
  }
  // Merge the ranks' moments in rank order: the same answer on every rank.
  std::vector<double> mine = {moments.count, moments.mean, moments.m2, moments.uncoated};
  std::vector<double> all(4 * comm->nprocs);
  MPI_Allgather(mine.data(), 4, MPI_DOUBLE, all.data(), 4, MPI_DOUBLE, world);
  rfb::CoatingMoments total;
  for (int p = 0; p < comm->nprocs; p++) {
    rfb::CoatingMoments part;
    part.count = all[4 * p];
    part.mean = all[4 * p + 1];
    part.m2 = all[4 * p + 2];
    part.uncoated = all[4 * p + 3];
    total.merge(part);
  }
  double sums[5] = {tallyLocal_.intervals, tallyLocal_.totalTime, tallyLocal_.entries, deposited,
                    static_cast<double>(inZone)};
  double sumsAll[5];
  MPI_Allreduce(sums, sumsAll, 5, MPI_DOUBLE, MPI_SUM, world);
  rfb::CirculationTally tally;
  tally.intervals = sumsAll[0] + tallyRestart_.intervals;
  tally.totalTime = sumsAll[1] + tallyRestart_.totalTime;
  tally.entries = sumsAll[2] + tallyRestart_.entries;

  statistics_[MEAN] = total.mean;
  statistics_[STD] = total.standardDeviation();
  statistics_[CV] = total.coefficientOfVariation();
  statistics_[UNCOATED] = total.uncoatedFraction();
  statistics_[CIRCULATION] = tally.meanCirculationTime();
  statistics_[ENTRIES] = tally.entries;
  statistics_[IN_ZONE_NOW] = sumsAll[4];
  statistics_[DEPOSITED] = sumsAll[3];
  statistics_[SPRAYED] = sprayedMass_;
  statistics_[OVERSPRAY] = oversprayMass_;
  // the cost: the slowest rank's seconds; tests per step summed over the ranks
  double cost[2] = {seconds_, static_cast<double>(tested_)}, costAll[2];
  MPI_Allreduce(&cost[0], &costAll[0], 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&cost[1], &costAll[1], 1, MPI_DOUBLE, MPI_SUM, world);
  statistics_[SECONDS] = costAll[0];
  statistics_[FULL_PASSES] = stepsCounted_ > 0 ? static_cast<double>(fullPasses_) / stepsCounted_ : 0.0;
  statistics_[TESTED_PER_STEP] = stepsCounted_ > 0 ? costAll[1] / stepsCounted_ : 0.0;
  statisticsStep_ = update->ntimestep;
}

double FixSprayCoating::compute_vector(int n)
{
  computeStatistics();
  return (n >= 0 && n < NOUTPUT) ? statistics_[n] : 0.0;
}

void FixSprayCoating::writeRow()
{
  computeStatistics();  // collective: every rank takes part
  if (!file_) return;
  fprintf(file_, BIGINT_FORMAT ",%.9g,%.12g,%.12g,%.12g,%.12g,%.12g,%.0f,%.0f,%.12g,%.12g,%.12g\n",
          update->ntimestep, now(), statistics_[MEAN], statistics_[STD], statistics_[CV],
          statistics_[UNCOATED], statistics_[CIRCULATION], statistics_[ENTRIES],
          statistics_[IN_ZONE_NOW], statistics_[DEPOSITED], statistics_[SPRAYED], statistics_[OVERSPRAY]);
  fflush(file_);  // whole rows only: a run that stops leaves a valid CSV
}

void FixSprayCoating::write_restart(FILE *fp)
{
  flushFlux();
  double local[3] = {tallyLocal_.intervals, tallyLocal_.totalTime, tallyLocal_.entries};
  double sums[3];
  MPI_Allreduce(local, sums, 3, MPI_DOUBLE, MPI_SUM, world);
  // tag and count first: a restart written by another layout stops with a message
  double state[2 + kRestartValues] = {kRestartTag, kRestartValues,
                                      sums[0] + tallyRestart_.intervals, sums[1] + tallyRestart_.totalTime,
                                      sums[2] + tallyRestart_.entries, sprayedMass_, oversprayMass_, clock_};
  if (comm->me == 0) {
    int size = sizeof(state);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(state, sizeof(double), 2 + kRestartValues, fp);
  }
}

void FixSprayCoating::restart(char *buf)
{
  double head[2];
  memcpy(head, buf, sizeof(head));
  if (head[0] != kRestartTag || head[1] != kRestartValues)
    error->all(FLERR, "Fix spray/coating: the restart file holds its state in another layout (written by "
                      "another version of the fix); start the coating from a fresh fix instead");
  double state[kRestartValues];
  memcpy(state, buf + sizeof(head), sizeof(state));
  clock_ = state[5];
  tallyRestart_.intervals = state[0];
  tallyRestart_.totalTime = state[1];
  tallyRestart_.entries = state[2];
  sprayedMass_ = state[3];
  oversprayMass_ = state[4];
  tallyLocal_ = rfb::CirculationTally();
  restoredFromRestart_ = true;
}
