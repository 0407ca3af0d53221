// CoatingStatistics: population statistics of the coating mass C_m over the particles
// (paper eq. 19: Cv = sigma / mean with the population standard deviation), built so that
// partial results from several MPI ranks merge exactly in a fixed order.
#pragma once

#include <cstdint>

namespace rfb {

struct CoatingMoments {
    double count = 0.0;      // particles
    double mean = 0.0;       // mean C_m
    double m2 = 0.0;         // sum of squared deviations from the mean
    double uncoated = 0.0;   // particles with C_m == 0

    void add(double coatingMass);
    // Chan et al. (1979) pairwise update: order-independent up to round-off, exact in count.
    void merge(const CoatingMoments& other);

    double variance() const { return count > 0.0 ? m2 / count : 0.0; }  // population
    double standardDeviation() const;
    double coefficientOfVariation() const;  // paper eq. 19; 0 when the mean is 0
    double uncoatedFraction() const { return count > 0.0 ? uncoated / count : 0.0; }
};

// Circulation time (paper, after eq. 19): time from leaving the spray zone to the next entry.
struct CirculationTally {
    double intervals = 0.0;     // completed exit -> entry intervals
    double totalTime = 0.0;     // sum of their durations, s
    double entries = 0.0;       // all entries into the zone, first ones included

    void entry(double lastExitTime, double now);  // lastExitTime < 0: never left before
    double meanCirculationTime() const { return intervals > 0.0 ? totalTime / intervals : 0.0; }
};

}  // namespace rfb
