// Small helpers shared by the CfdDemCoupling*.C files.
#ifndef CfdDemCouplingTools_H
#define CfdDemCouplingTools_H

#include <chrono>

#include "fvCFD.H"
#include "Vector3.h"

namespace Foam
{
namespace cfdDemTools
{

inline double secondsSince(const std::chrono::steady_clock::time_point& start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

inline rfb::Vector3 toRfb(const vector& v) { return rfb::Vector3(v.x(), v.y(), v.z()); }

} // namespace cfdDemTools
} // namespace Foam

#endif
