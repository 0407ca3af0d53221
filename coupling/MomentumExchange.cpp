#include "MomentumExchange.h"

#include <cmath>
#include <map>

namespace rfb {

namespace {
const std::map<std::string, DragLaw>& registry()
{
    static const std::map<std::string, DragLaw> laws = {
        {"ErgunWenYu", &dragErgunWenYu},  // the paper's, eqs. 5, 6, 13, 14
        {"Ergun", &dragErgun},
        {"WenYu", &dragWenYu},
        {"DiFelice", &dragDiFelice},
        {"Beetstra", &dragBeetstra},
    };
    return laws;
}
}  // namespace

DragLaw dragLawByName(const std::string& name)
{
    const auto it = registry().find(name);
    return it == registry().end() ? nullptr : it->second;
}

std::vector<std::string> dragLawNames()
{
    std::vector<std::string> names;
    for (const auto& entry : registry()) names.push_back(entry.first);
    return names;
}

MomentumExchange::MomentumExchange(DragLaw law, double fluidDensity, double viscosity, double voidageExponent)
    : law_(law), fluidDensity_(fluidDensity), viscosity_(viscosity), voidageExponent_(voidageExponent)
{
}

void MomentumExchange::computeCoefficients(const std::vector<ExchangeParticle>& particles,
                                           const std::vector<double>& voidage,
                                           const std::vector<Vector3>& fluidVelocity, int cellCount)
{
    particleCoefficient_.assign(particles.size(), 0.0);
    cellCoefficient_.assign(cellCount, 0.0);
    cellMomentum_.assign(cellCount, Vector3{});
    for (size_t j = 0; j < particles.size(); ++j) {
        const ExchangeParticle& p = particles[j];
        const DragInput in{voidage[p.cell], norm(fluidVelocity[p.cell] + p.fluidOffset - p.velocity), p.diameter,
                           fluidDensity_, viscosity_};
        double k = law_(in);
        if (voidageExponent_ != 0.0) k *= std::pow(in.voidage, voidageExponent_);
        particleCoefficient_[j] = k;
        cellCoefficient_[p.cell] += k;
        cellMomentum_[p.cell] += (p.velocity - p.fluidOffset) * k;
    }
}

std::vector<Vector3> MomentumExchange::particleForces(const std::vector<ExchangeParticle>& particles,
                                                      const std::vector<Vector3>& fluidVelocity) const
{
    std::vector<Vector3> forces(particles.size());
    for (size_t j = 0; j < particles.size(); ++j)
        forces[j] = (fluidVelocity[particles[j].cell] + particles[j].fluidOffset - particles[j].velocity) *
                    particleCoefficient_[j];
    return forces;
}

Vector3 MomentumExchange::totalGasForce(const std::vector<Vector3>& fluidVelocity) const
{
    Vector3 total;
    for (size_t c = 0; c < cellCoefficient_.size(); ++c)
        total -= fluidVelocity[c] * cellCoefficient_[c] - cellMomentum_[c];
    return total;
}

}  // namespace rfb
