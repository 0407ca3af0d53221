#include "ParticleRouter.h"

#include <numeric>
#include <stdexcept>

namespace rfb {

ParticleRouter::ParticleRouter(MPI_Comm comm) : comm_(comm)
{
    MPI_Comm_size(comm_, &size_);
}

namespace {
std::vector<int> scaled(const std::vector<int>& counts, int width)
{
    std::vector<int> out(counts.size());
    for (size_t i = 0; i < counts.size(); ++i) out[i] = counts[i] * width;
    return out;
}
std::vector<int> offsets(const std::vector<int>& counts)
{
    std::vector<int> out(counts.size(), 0);
    for (size_t i = 1; i < counts.size(); ++i) out[i] = out[i - 1] + counts[i - 1];
    return out;
}
}  // namespace

std::vector<double> ParticleRouter::send(const std::vector<double>& records, int width,
                                         const std::vector<int>& destinations)
{
    const int n = static_cast<int>(destinations.size());
    if (static_cast<int>(records.size()) != n * width) throw std::invalid_argument("records and destinations differ in length");
    sendCounts_.assign(size_, 0);
    for (int d : destinations) {
        if (d < 0 || d >= size_) throw std::invalid_argument("destination rank out of range");
        ++sendCounts_[d];
    }
    // Pack by destination, remembering where each record came from.
    std::vector<int> cursor = offsets(sendCounts_);
    order_.assign(n, 0);
    std::vector<double> packed(records.size());
    for (int p = 0; p < n; ++p) {
        const int slot = cursor[destinations[p]]++;
        order_[slot] = p;
        std::copy(records.begin() + static_cast<long>(p) * width, records.begin() + static_cast<long>(p + 1) * width,
                  packed.begin() + static_cast<long>(slot) * width);
    }
    receiveCounts_.assign(size_, 0);
    MPI_Alltoall(sendCounts_.data(), 1, MPI_INT, receiveCounts_.data(), 1, MPI_INT, comm_);
    received_ = std::accumulate(receiveCounts_.begin(), receiveCounts_.end(), 0);
    std::vector<double> incoming(static_cast<size_t>(received_) * width);
    const std::vector<int> sc = scaled(sendCounts_, width), rc = scaled(receiveCounts_, width);
    const std::vector<int> so = offsets(sc), ro = offsets(rc);
    MPI_Alltoallv(packed.data(), sc.data(), so.data(), MPI_DOUBLE, incoming.data(), rc.data(), ro.data(),
                  MPI_DOUBLE, comm_);
    return incoming;
}

std::vector<double> ParticleRouter::reply(const std::vector<double>& answers, int width)
{
    if (static_cast<int>(answers.size()) != received_ * width) throw std::invalid_argument("one answer per received record");
    const int n = static_cast<int>(order_.size());
    std::vector<double> packed(static_cast<size_t>(n) * width);
    const std::vector<int> sc = scaled(receiveCounts_, width), rc = scaled(sendCounts_, width);
    const std::vector<int> so = offsets(sc), ro = offsets(rc);
    MPI_Alltoallv(answers.data(), sc.data(), so.data(), MPI_DOUBLE, packed.data(), rc.data(), ro.data(),
                  MPI_DOUBLE, comm_);
    std::vector<double> result(packed.size());
    for (int slot = 0; slot < n; ++slot)
        std::copy(packed.begin() + static_cast<long>(slot) * width, packed.begin() + static_cast<long>(slot + 1) * width,
                  result.begin() + static_cast<long>(order_[slot]) * width);
    return result;
}

int ParticleRouter::partners() const
{
    int count = 0;
    for (int r = 0; r < size_; ++r)
        if (sendCounts_.size() == static_cast<size_t>(size_) && (sendCounts_[r] || receiveCounts_[r])) ++count;
    return count;
}

}  // namespace rfb
