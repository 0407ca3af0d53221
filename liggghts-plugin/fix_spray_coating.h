/* fix spray/coating: a conical spray zone fixed in the lab; per-particle coating mass C_m
   (paper eq. 19), passes, time in the zone, last exit, and the population statistics. */

#ifdef FIX_CLASS
// Registered at run time by style_registry.cpp, not through style_fix.h.
#else

#ifndef LMP_FIX_SPRAY_COATING_H
#define LMP_FIX_SPRAY_COATING_H

#include <memory>
#include <string>
#include <vector>

#include "fix.h"
#include "CoatingStatistics.h"
#include "SprayCone.h"
#include "SprayShadow.h"

namespace LAMMPS_NS {

class FixSprayCoating : public Fix {
 public:
  FixSprayCoating(class LAMMPS *, int, char **);
  ~FixSprayCoating();
  void post_create();
  void grow_arrays(int);
  int setmask();
  void init();
  void setup(int);
  void end_of_step();
  void pre_exchange();
  void post_run();
  double compute_vector(int);
  void write_restart(FILE *);
  void restart(char *);

  // Columns of the per-particle array (dump as f_ID[column + 1]).
  enum Column { COATING = 0, PASSES, TIME_IN_ZONE, LAST_EXIT, IN_ZONE, NCOLUMNS };
  enum Model { RESIDENCE, FLUX, SHADOW };
  enum Output { MEAN = 0, STD, CV, UNCOATED, CIRCULATION, ENTRIES, IN_ZONE_NOW, DEPOSITED,
                SPRAYED, OVERSPRAY, SECONDS, FULL_PASSES, TESTED_PER_STEP, NOUTPUT };
  // Entries MEAN to OVERSPRAY are the physics, written to the CSV; SECONDS to TESTED_PER_STEP
  // are the fix's own cost (the skip's measured saving).
  static constexpr int kMaxReduceEvery = 64;  // steps pending in the flux model: bits of a mask

 private:
  void parse(int narg, char **arg);
  void openFile();
  rfb::SprayCone currentCone() const;
  double now() const;
  void updateZone();
  bool visit(int i, const rfb::SprayCone &cone, double t, double dt);
  bool needFullPass() const;
  void depositFlux(const std::vector<int> &inZone);
  void flushFlux();
  void depositShadow(const rfb::SprayCone &cone);
  void computeStatistics();
  void writeRow();
  double **coatingArray();

  rfb::SprayCone cone_;
  std::unique_ptr<rfb::SprayShadow> shadow_;
  Model model_;
  double sprayRate_;          // kg/s (flux, shadow)
  int rays_;
  std::string frameId_;
  class FixRotatingFrame *frame_;
  std::string propertyId_;
  class FixPropertyAtom *property_;
  bool growCallback_;  // registered with the atoms: array_atom follows the store when it moves
  std::string fileName_;
  FILE *file_;
  int fileEvery_;
  bool fileOpened_;
  bool restoredFromRestart_;  // restart() ran: the CSV is appended to

  // Global running totals (identical on all ranks after each step's reduction, in restarts).
  double sprayedMass_;        // kg sprayed since the start (flux, shadow)
  double oversprayMass_;      // kg that met no particle
  rfb::CirculationTally tallyLocal_;  // this rank's part since the last restart
  rfb::CirculationTally tallyRestart_; // totals read from a restart file (rank 0)

  double clock_;              // simulated time, s (kept in restarts)
  bigint statisticsStep_;
  double start_;              // s on clock_: the spray is off before (keyword start)
  bool startAnnounced_;
  double statistics_[NOUTPUT];

  // Skip (keyword skip): between full passes only the particles that can reach the cone are
  // tested, those within skin + coneBudget_ of it at the last full pass. A full pass comes at
  // every neighbour-list build (no particle has moved more than the skin since), and when the
  // cone has turned by more than coneBudget_ at its farthest point.
  bool skipRequested_;        // keyword skip (default yes)
  bool skipActive_;           // and the neighbour settings make it safe (init)
  std::vector<int> candidates_;
  bool candidatesValid_;
  bigint candidatesBuild_;    // neighbor->ncalls at the last full pass
  int candidatesNlocal_;
  double candidatesAngle_;    // frame angle at the last full pass
  double coneReach_;          // SprayCone::reachFromAxis of the frame axis (m)
  double coneBudget_;         // m
  double margin_;             // skin + coneBudget_ (m)

  // The flux model's global area sum (keyword reduce): the areas of up to reduceEvery_ steps are
  // summed over the ranks in one MPI_Allreduce; each particle keeps a bit per pending step it
  // spent in the zone, and the masses are added in step order, as a per-step sum would.
  int reduceEvery_;
  int pendingSteps_;
  double pendingArea_[kMaxReduceEvery];
  double pendingMass_[kMaxReduceEvery];
  std::vector<unsigned long long> pendingBits_;  // per local particle
  std::vector<int> pendingTouched_;
  std::vector<int> inZoneScratch_;

  // The fix's own cost (global vector 11-13).
  double seconds_;
  bigint stepsCounted_, fullPasses_, tested_;  // steps with the spray on, full passes, visits
};

}  // namespace LAMMPS_NS

#endif
#endif
