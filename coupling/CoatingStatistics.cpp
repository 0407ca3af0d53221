#include "CoatingStatistics.h"

#include <cmath>

namespace rfb {

void CoatingMoments::add(double coatingMass)
{
    count += 1.0;
    const double delta = coatingMass - mean;
    mean += delta / count;
    m2 += delta * (coatingMass - mean);
    if (coatingMass == 0.0) uncoated += 1.0;
}

void CoatingMoments::merge(const CoatingMoments& other)
{
    if (other.count == 0.0) return;
    if (count == 0.0) {
        *this = other;
        return;
    }
    const double total = count + other.count;
    const double delta = other.mean - mean;
    mean += delta * other.count / total;
    m2 += other.m2 + delta * delta * count * other.count / total;
    count = total;
    uncoated += other.uncoated;
}

double CoatingMoments::standardDeviation() const { return std::sqrt(variance()); }

double CoatingMoments::coefficientOfVariation() const
{
    return mean != 0.0 ? standardDeviation() / mean : 0.0;
}

void CirculationTally::entry(double lastExitTime, double now)
{
    entries += 1.0;
    if (lastExitTime >= 0.0) {
        intervals += 1.0;
        totalTime += now - lastExitTime;
    }
}

}  // namespace rfb
