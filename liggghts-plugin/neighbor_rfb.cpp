/* NeighborRfb: see neighbor_rfb.h. The stock build it matches entry for entry is
   Neighbor::granular_bin_no_newton of LIGGGHTS 3.8 (neigh_gran.cpp): for each local atom i in
   order, the bins of its stencil in order, each bin's atoms in increasing index (bin_atoms links
   them so), a pair kept when j > i and |x_i - x_j|^2 <= ((r_i + r_j) c + skin)^2 (c the contact
   distance factor); of a kept pair whose centres are closer than (r_i + r_j) c the contact flag
   and history are copied from fix contact/history's partner of i with j's tag, if any, and are
   zero otherwise. */

#include "neighbor_rfb.h"

#include <algorithm>

#include "atom.h"
#include "error.h"
#include "fix_contact_history.h"
#include "my_page.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "pair_gran_paper.h"

using namespace LAMMPS_NS;

NeighborRfb::NeighborRfb(LAMMPS *lmp)
    : Neighbor(lmp), blockSize_{1, 1, 1}, nBlocks_{0, 0, 0}, reach_{0, 0, 0}, fastBuilds_(0), stockBuilds_(0)
{
}

namespace {

// The request of liggghts-rfb's pair_style gran, unless it asked for the stock build (lists stock).
bool fastListsRequested(const NeighRequest *rq)
{
  if (!rq || !rq->pair || !rq->requestor) return false;
  const PairGranPaper *pair = dynamic_cast<PairGranPaper *>(static_cast<Pair *>(rq->requestor));
  return pair && pair->fastLists();
}

}  // namespace

void NeighborRfb::choose_build(int index, NeighRequest *rq)
{
  Neighbor::choose_build(index, rq);
  // which build runs is asked at every build (granularBlocksNoNewton): init keeps the builds it
  // chose when the requests of a new run look the same, and a new pair_style gran (its lists
  // keyword changed) can take the old one's address
  if (pair_build[index] == &NeighborRfb::granular_bin_no_newton)
    pair_build[index] = static_cast<PairPtr>(&NeighborRfb::granularBlocksNoNewton);
}

bool NeighborRfb::blocksApply() const
{
  // what the block build does not reproduce: leave it to the stock build
  if (exclude || includegroup || triclinic || dimension != 3) return false;
  // a bin offset must name one (dx, dy, dz) for the stencil to be read back; the stock build's
  // local atoms must have their whole stencil inside the bin grid (setup_bins pads it so)
  if (mbinx <= 2 * sx || mbiny <= 2 * sy || mbinz <= 2 * sz) return false;
  return true;
}

bool NeighborRfb::binAtomsIntoBlocks()
{
  // every atom's bin by the function bin_atoms uses, then the atoms sorted by block (a counting
  // sort, in increasing index within a block) with their coordinates, radii and bins alongside,
  // so that the blocks after a block are five runs contiguous in memory
  double **x = atom->x;
  const double *radius = atom->radius;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int d = 0; d < 3; d++) {
    const int s = d == 0 ? sx : d == 1 ? sy : sz;
    const int m = d == 0 ? mbinx : d == 1 ? mbiny : mbinz;
    blockSize_[d] = std::max(s, 1);
    nBlocks_[d] = (m + blockSize_[d] - 1) / blockSize_[d];
  }
  const int nBlocks = nBlocks_[0] * nBlocks_[1] * nBlocks_[2];
  atomBin_.resize(3 * static_cast<size_t>(nall));
  atomBlock_.resize(nall);
  blockStart_.assign(nBlocks + 1, 0);
  for (int j = 0; j < nall; j++) {
    int ix, iy, iz;
    coord2bin(x[j], ix, iy, iz);
    if (ix < 0 || ix >= mbinx || iy < 0 || iy >= mbiny || iz < 0 || iz >= mbinz) return false;
    if (j < nlocal && (ix < sx || ix >= mbinx - sx || iy < sy || iy >= mbiny - sy || iz < sz || iz >= mbinz - sz))
      return false;
    atomBin_[3 * j] = ix;
    atomBin_[3 * j + 1] = iy;
    atomBin_[3 * j + 2] = iz;
    const int block = ((iz / blockSize_[2]) * nBlocks_[1] + iy / blockSize_[1]) * nBlocks_[0] + ix / blockSize_[0];
    atomBlock_[j] = block;
    blockStart_[block + 1]++;
  }
  for (int b = 0; b < nBlocks; b++) blockStart_[b + 1] += blockStart_[b];
  fill_.assign(blockStart_.begin(), blockStart_.end() - 1);
  sorted_.resize(nall);
  for (int j = 0; j < nall; j++) {
    Sorted &e = sorted_[fill_[atomBlock_[j]]++];
    e.x = x[j][0];
    e.y = x[j][1];
    e.z = x[j][2];
    e.radius = radius[j];
    e.index = j;
    e.binX = atomBin_[3 * j];
    e.binY = atomBin_[3 * j + 1];
    e.binZ = atomBin_[3 * j + 2];
  }
  return true;
}

void NeighborRfb::buildStencilTable(const NeighList *list)
{
  // the atoms of a block's neighbours lie within 2 s - 1 bins of each atom of it
  for (int d = 0; d < 3; d++) reach_[d] = 2 * blockSize_[d] - 1;
  const int wx = 2 * reach_[0] + 1, wy = 2 * reach_[1] + 1, wz = 2 * reach_[2] + 1;
  stencilTable_.assign(static_cast<size_t>(wx) * wy * wz, -1);
  for (int dz = -sz; dz <= sz; dz++)
    for (int dy = -sy; dy <= sy; dy++)
      for (int dx = -sx; dx <= sx; dx++) {
        const int offset = dz * mbiny * mbinx + dy * mbinx + dx;
        for (int k = 0; k < list->nstencil; k++)
          if (list->stencil[k] == offset) {
            stencilTable_[((dz + reach_[2]) * wy + dy + reach_[1]) * wx + dx + reach_[0]] = k;
            break;
          }
      }
}

void NeighborRfb::granularBlocksNoNewton(NeighList *list)
{
  // another granular list, or lists stock: LIGGGHTS' own build
  const NeighRequest *rq = list->index >= 0 && list->index < old_nrequest ? old_requests[list->index] : nullptr;
  if (!fastListsRequested(rq)) {
    granular_bin_no_newton(list);
    return;
  }
  if (!blocksApply()) {
    stockBuilds_++;
    granular_bin_no_newton(list);
    return;
  }
  bin_atoms();  // the stock bins stay what other users of them (mesh neighbour lists) read
  if (!binAtomsIntoBlocks()) {
    stockBuilds_++;
    granular_bin_no_newton(list);
    return;
  }
  fastBuilds_++;
  buildStencilTable(list);

  const int *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const double factor = contactDistanceFactor, skinDistance = skin;
  const int wx = 2 * reach_[0] + 1, wy = 2 * reach_[1] + 1;

  // Every pair of atoms once: within a block, and from a block to the 13 blocks after it (the
  // forward half of its 26 neighbours, as five runs contiguous in memory). The pair belongs to
  // the list of its lower index, as in the stock build (a ghost's index is above every local
  // one); the test is the stock build's arithmetic, which gives the same bits either way round
  // (x_i - x_j is -(x_j - x_i) exactly, r_i + r_j is r_j + r_i).
  found_.clear();
  const Sorted *entries = sorted_.data();
  const int nSorted = static_cast<int>(sorted_.size());
  auto test = [&](const Sorted &p, const Sorted &q) {
    const bool pLower = p.index < q.index;
    const Sorted &lo = pLower ? p : q, &hi = pLower ? q : p;
    if (lo.index >= nlocal) return;  // two ghosts
    const double delx = lo.x - hi.x;
    const double dely = lo.y - hi.y;
    const double delz = lo.z - hi.z;
    const double rsq = delx * delx + dely * dely + delz * delz;
    const double radsum = (lo.radius + hi.radius) * factor;
    const double cutsq = (radsum + skinDistance) * (radsum + skinDistance);
    if (rsq <= cutsq) {
      const int k = stencilTable_[((hi.binZ - lo.binZ + reach_[2]) * wy + hi.binY - lo.binY + reach_[1]) * wx +
                                  hi.binX - lo.binX + reach_[0]];
      if (k >= 0) found_.push_back({lo.index, {k, hi.index, rsq < radsum * radsum}});
    }
  };
  for (int first = 0; first < nSorted;) {
    const int block = atomBlock_[entries[first].index];
    const int last = blockStart_[block + 1];
    const int bx = block % nBlocks_[0], by = (block / nBlocks_[0]) % nBlocks_[1], bz = block / (nBlocks_[0] * nBlocks_[1]);
    // the runs of blocks after this one: (bx+1, by, bz); (bx-1..bx+1, by+1, bz); (bx-1..bx+1, by-1..by+1, bz+1)
    int runFirst[5], runLast[5], runs = 0;
    auto addRun = [&](int x0, int x1, int y, int z) {
      x0 = std::max(x0, 0);
      x1 = std::min(x1, nBlocks_[0] - 1);
      if (x0 > x1 || y < 0 || y >= nBlocks_[1] || z >= nBlocks_[2]) return;
      const int row = (z * nBlocks_[1] + y) * nBlocks_[0];
      runFirst[runs] = blockStart_[row + x0];
      runLast[runs] = blockStart_[row + x1 + 1];
      runs++;
    };
    addRun(bx + 1, bx + 1, by, bz);
    addRun(bx - 1, bx + 1, by + 1, bz);
    for (int y = by - 1; y <= by + 1; y++) addRun(bx - 1, bx + 1, y, bz + 1);
    for (int e = first; e < last; e++) {
      const Sorted &p = entries[e];
      for (int c = e + 1; c < last; c++) test(p, entries[c]);
      for (int r = 0; r < runs; r++)
        for (int c = runFirst[r]; c < runLast[r]; c++) test(p, entries[c]);
    }
    first = last;
  }

  // grouped by atom (a counting sort), each atom's pairs in the stock order: by stencil index,
  // then by index (a handful of pairs each)
  keptCount_.assign(nlocal, 0);
  for (const Found &f : found_) keptCount_[f.owner]++;
  keptStart_.assign(nlocal, 0);
  for (int i = 1; i < nlocal; i++) keptStart_[i] = keptStart_[i - 1] + keptCount_[i - 1];
  kept_.resize(found_.size());
  fill_.assign(keptStart_.begin(), keptStart_.end());
  for (const Found &f : found_) kept_[fill_[f.owner]++] = f.pair;
  for (int i = 0; i < nlocal; i++) {
    const size_t start = keptStart_[i], end = start + keptCount_[i];
    for (size_t a = start + 1; a < end; a++) {
      const Kept item = kept_[a];
      size_t b = a;
      for (; b > start && (kept_[b - 1].stencilIndex > item.stencilIndex ||
                           (kept_[b - 1].stencilIndex == item.stencilIndex && kept_[b - 1].j > item.j));
           b--)
        kept_[b] = kept_[b - 1];
      kept_[b] = item;
    }
  }

  // written out in the order of the atoms, as the stock build writes them
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  MyPage<int> *ipage = list->ipage;
  FixContactHistory *history = list->fix_history;
  NeighList *historyList = history ? list->listgranhistory : nullptr;
  MyPage<int> *flagPage = historyList ? historyList->ipage : nullptr;
  MyPage<double> *historyPage = historyList ? historyList->dpage : nullptr;
  const int dnum = historyList ? historyList->dnum : 0;
  ipage->reset();
  if (history) {
    flagPage->reset();
    historyPage->reset();
  }
  int inum = 0;
  for (int i = 0; i < nlocal; i++) {
    const int n = keptCount_[i];
    if (n > oneatom) error->one(FLERR, "Neighbor list overflow, boost neigh_modify one");
    int *neighptr = ipage->vget();
    int *flagptr = nullptr;
    double *historyptr = nullptr;
    if (history) {
      flagptr = flagPage->vget();
      historyptr = historyPage->vget();
      if (!flagptr || !historyptr) error->one(FLERR, "Neighbor list overflow, boost neigh_modify one");
    }
    int nn = 0;
    for (int m = 0; m < n; m++) {
      const Kept &pair = kept_[keptStart_[i] + m];
      neighptr[m] = pair.j;
      if (!history) continue;
      int p = history->n_partner(i);
      if (pair.touching)
        for (p = 0; p < history->n_partner(i); p++)
          if (history->partner(i, p) == tag[pair.j]) break;
      if (pair.touching && p < history->n_partner(i)) {
        flagptr[m] = 1;
        const double *values = history->contacthistory(i, p);
        for (int d = 0; d < dnum; d++) historyptr[nn++] = values[d];
      } else {
        flagptr[m] = 0;
        for (int d = 0; d < dnum; d++) historyptr[nn++] = 0.0;
      }
    }
    ilist[inum++] = i;
    firstneigh[i] = neighptr;
    numneigh[i] = n;
    ipage->vgot(n);
    if (ipage->status()) error->one(FLERR, "Neighbor list overflow, boost neigh_modify one");
    if (history) {
      historyList->firstneigh[i] = flagptr;
      historyList->firstdouble[i] = historyptr;
      flagPage->vgot(n);
      historyPage->vgot(nn);
    }
  }
  list->inum = inum;
}
