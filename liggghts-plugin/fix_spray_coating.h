/* fix spray/coating: a conical spray zone fixed in the lab; per-particle coating mass C_m
   (paper eq. 19), passes, time in the zone, last exit, and the population statistics. */

#ifdef FIX_CLASS
// Registered at run time by style_registry.cpp, not through style_fix.h.
#else

#ifndef LMP_FIX_SPRAY_COATING_H
#define LMP_FIX_SPRAY_COATING_H

#include <memory>
#include <string>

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
  int setmask();
  void init();
  void setup(int);
  void end_of_step();
  double compute_vector(int);
  void write_restart(FILE *);
  void restart(char *);

  // Columns of the per-particle array (dump as f_ID[column + 1]).
  enum Column { COATING = 0, PASSES, TIME_IN_ZONE, LAST_EXIT, IN_ZONE, NCOLUMNS };
  enum Model { RESIDENCE, FLUX, SHADOW };
  enum Output { MEAN = 0, STD, CV, UNCOATED, CIRCULATION, ENTRIES, IN_ZONE_NOW, DEPOSITED,
                SPRAYED, OVERSPRAY, NOUTPUT };

 private:
  void parse(int narg, char **arg);
  void openFile();
  rfb::SprayCone currentCone() const;
  double now() const;
  void updateZone();
  void depositFlux();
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
};

}  // namespace LAMMPS_NS

#endif
#endif
