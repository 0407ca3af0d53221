/* NeighborRfb: LIGGGHTS' Neighbor with a faster build of the granular half list (newton off,
   bins), the list that pair_style gran asks for. It replaces the instance's Neighbor when the
   plugin's styles are registered (style_registry.cpp), before the input script runs.

   Why: in the coupled bed the lists are rebuilt whenever the fastest particle has moved half the
   skin, so as often per simulated second at any DEM step; LIGGGHTS' build
   (Neighbor::granular_bin_no_newton) was 17-21 % of a coupled run's perf samples, more than the
   contact loop (docs/work-precision.md#in-the-coupled-bed-the-neighbour-builds). Its bins are half the
   cutoff wide, so every atom visits a stencil of up to 125 bins, most of them empty, and walks
   each bin's linked list, skipping the half of the atoms that precede it.

   What it does instead: the same bins are grouped into blocks of s x s x s (s the stencil's
   reach, so a block is at least the cutoff wide) and the atoms sorted by block, with their
   coordinates, radii and bins alongside; every pair of atoms is tested once, within a block and
   from a block to the 13 blocks after it, by the stock build's test in the stock build's
   arithmetic; a kept pair goes to the list of its lower index (as in the stock build), and each
   atom's pairs are sorted into the stock order (by stencil index, then by index). The list, its
   contact flags and its contact history come out the same, entry for entry, so the pair loop sums
   in the same order and the trajectories are the same to the bit
   (tests/integration/test_pair_gran_paper.cpp). A build it does not cover (type or group
   exclusions, neigh_modify include, 2d or triclinic boxes, a box too small for unique stencil
   offsets, an atom outside the bins) runs the stock build; `pair_style gran ... lists stock` asks for the stock build. */

#ifndef RFB_NEIGHBOR_RFB_H
#define RFB_NEIGHBOR_RFB_H

#include <vector>

#include "neighbor.h"

namespace LAMMPS_NS {

class NeighborRfb : public Neighbor {
 public:
  explicit NeighborRfb(class LAMMPS *);

  // Builds of pair_style gran's list (lists fast) by this class, and by the stock function where
  // this class does not apply, for tests and benchmarks (lists stock counts in neither).
  bigint fastBuilds() const { return fastBuilds_; }
  bigint stockBuilds() const { return stockBuilds_; }

 protected:
  void choose_build(int index, class NeighRequest *rq);

 private:
  void granularBlocksNoNewton(class NeighList *list);
  bool blocksApply() const;
  bool binAtomsIntoBlocks();
  void buildStencilTable(const class NeighList *list);

  // One kept pair of the atom being built: its stencil index, the neighbour, and whether the two
  // overlap (the stock build copies the contact history of an overlapping pair only).
  struct Kept {
    int stencilIndex;
    int j;
    bool touching;
  };

  // An atom in block order: what the distance test and the stencil lookup read, together.
  struct Sorted {
    double x, y, z, radius;
    int index, binX, binY, binZ;
  };

  // per atom (local and ghost): its bin's coordinates in the local bin grid (x, y, z), its block
  std::vector<int> atomBin_, atomBlock_;
  // the atoms by block: blockStart_[b] .. blockStart_[b + 1] in sorted_
  std::vector<int> blockStart_, fill_;
  std::vector<Sorted> sorted_;
  int blockSize_[3], nBlocks_[3];
  // stencil index of a bin offset (dx, dy, dz), offsets within +-reach_, -1 outside the stencil
  std::vector<int> stencilTable_;
  int reach_[3];
  // a kept pair and the atom whose list it belongs to, as found
  struct Found {
    int owner;
    Kept pair;
  };

  // the pairs as found, then by atom (keptStart_[i], keptCount_[i]), written out in atom order
  std::vector<Found> found_;
  std::vector<Kept> kept_;
  std::vector<int> keptStart_, keptCount_;
  bigint fastBuilds_, stockBuilds_;
};

}  // namespace LAMMPS_NS

#endif
