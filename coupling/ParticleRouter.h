// ParticleRouter: moves per-particle records from the rank that integrates a particle (the
// DEM decomposition) to the rank that owns the cell it is in (the CFD decomposition), and the
// answers back, point to point. Sizes exchanged are per rank pair (MPI_Alltoall of one count
// per rank); no array sized by the global particle count is reduced or gathered.
//
// Usage per coupling step:
//   router.send(records, destinations)  -> the records this rank owns the cells of
//   ... compute one answer per received record (same order) ...
//   router.reply(answers)               -> the answers to this rank's records, in its order
#pragma once

#include <mpi.h>

#include <vector>

namespace rfb {

class ParticleRouter {
public:
    explicit ParticleRouter(MPI_Comm comm);

    // `records` holds `width` doubles per particle; destinations[p] is the rank owning it.
    // Returns the records received (width doubles each), grouped by source rank.
    std::vector<double> send(const std::vector<double>& records, int width, const std::vector<int>& destinations);

    // `answers` holds `width` doubles per received record, in the order send() returned them.
    // Returns width doubles per record of the last send(), in the caller's original order.
    std::vector<double> reply(const std::vector<double>& answers, int width);

    int receivedCount() const { return received_; }
    // Ranks this rank exchanged particles with in the last send (for reports).
    int partners() const;

private:
    MPI_Comm comm_;
    int size_;
    std::vector<int> sendCounts_, receiveCounts_;  // particles per rank
    std::vector<int> order_;                        // original index of each packed record
    int received_ = 0;
};

}  // namespace rfb
