/* pair_style gran in liggghts-rfb: LIGGGHTS' own style, with the paper's contact law (linear
   spring and dashpot, Coulomb slider on a tangential spring with history; paper eqs. 9-12) in one
   specialised loop, the "paper kernel". It takes the place of the stock style's entry under the
   same name (LIGGGHTS' fixes find the granular pair style by the exact name "gran"), and computes
   the same forces, torques and shear history to the bit, at a fraction of the cost. Other models,
   and any feature of the stock style outside that law (energy and virial tallies, contact-force
   storage, rigid bodies, frozen groups, relaxation), run the stock loop, so results never depend
   on which loop ran; `kernel stock` forces the stock loop. Its neighbour lists are built by
   NeighborRfb (neighbor_rfb.h), the same lists faster; `lists stock` asks for LIGGGHTS' build. */

#ifdef PAIR_CLASS
// Registered at run time by style_registry.cpp, not through style_pair.h.
#else

#ifndef LMP_PAIR_GRAN_PAPER_H
#define LMP_PAIR_GRAN_PAPER_H

#include "pair_gran_proxy_decl.h"

namespace LAMMPS_NS {

class PairGranPaper : public PairGranProxy {
 public:
  explicit PairGranPaper(class LAMMPS *);
  void settings(int, char **);
  void init_granular();
  void compute_force(int eflag, int vflag, int addflag);

  // Counters for tests and benchmarks: calls of compute_force by the specialised loop and by the
  // stock one.
  bigint fastCalls() const { return fastCalls_; }
  bigint stockCalls() const { return stockCalls_; }
  // keyword lists (default fast): the neighbour lists of this style built by NeighborRfb
  // (neighbor_rfb.h), or by LIGGGHTS' own build
  bool fastLists() const { return fastLists_; }

 private:
  bool fastPathApplies(int eflag, int vflag, int addflag);
  void computeFast();

  bool paperLaw_;     // settings() named the paper's law
  bool kernelPaper_;  // keyword kernel (default paper)
  bool fastLists_;    // keyword lists (default fast)
  bool absoluteDamping_, tangentialDamping_, limitForce_;
  double **kn_, **kt_, **gammaN_, **gammaT_, **friction_;  // per type pair, from force->registry
  int shearOffset_;  // of "shearx" in a contact's history
  bigint fastCalls_, stockCalls_;
};

}  // namespace LAMMPS_NS

#endif
#endif
