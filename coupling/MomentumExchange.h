// MomentumExchange: the per-particle drag and its equal and opposite share in the gas cells.
//
// For each particle in a cell the drag law gives K_j (kg/s) from the cell voidage and the slip
// |U - V_j| at the start of the step. The gas gets, per cell, the implicit coefficient
// sum K_j and the explicit part sum K_j V_j; after the gas solve each particle gets
// F_j = K_j (U_new - V_j). Summed over particles this is exactly minus what the gas received,
// sum_j K_j U_new - sum_j K_j V_j, whatever the cell.
#pragma once

#include <string>
#include <vector>

#include "DragLaws.h"
#include "Vector3.h"

namespace rfb {

using DragLaw = double (*)(const DragInput&);

// Run-time selection by name: adding a law is one function in DragLaws plus one line here.
DragLaw dragLawByName(const std::string& name);  // nullptr when unknown
std::vector<std::string> dragLawNames();

struct ExchangeParticle {
    int cell;           // local cell index
    Vector3 velocity;   // m/s
    double diameter;    // m
    // Gas velocity at the particle minus its cell's value, from the previous gas field
    // (zero: the paper's cell value). Lagged, so that the gas can take the same offset
    // explicitly and the exchange stays balanced to round-off.
    Vector3 fluidOffset;
};

class MomentumExchange {
public:
    // voidageExponent: the law's coefficient is multiplied by eps^voidageExponent. The laws
    // give the total fluid force on a particle (the paper's eqs. 13, 14: model B); model A
    // exchanges eps times it and adds the pressure-gradient force -V_p grad p separately.
    MomentumExchange(DragLaw law, double fluidDensity, double viscosity, double voidageExponent = 0.0);

    // coefficient K_j for every particle; sums per cell. voidage and fluidVelocity per cell.
    void computeCoefficients(const std::vector<ExchangeParticle>& particles, const std::vector<double>& voidage,
                             const std::vector<Vector3>& fluidVelocity, int cellCount);

    // Per cell: sum K_j (kg/s) and sum K_j (V_j - offset_j) (kg m/s^2).
    const std::vector<double>& cellCoefficient() const { return cellCoefficient_; }
    const std::vector<Vector3>& cellMomentum() const { return cellMomentum_; }
    const std::vector<double>& particleCoefficient() const { return particleCoefficient_; }

    // F_j = K_j (U_cell + offset_j - V_j) with the gas velocity after the solve.
    std::vector<Vector3> particleForces(const std::vector<ExchangeParticle>& particles,
                                        const std::vector<Vector3>& fluidVelocity) const;

    // The force the gas received in each cell: -(sum K_j U - sum K_j V_j).
    Vector3 totalGasForce(const std::vector<Vector3>& fluidVelocity) const;

private:
    DragLaw law_;
    double fluidDensity_, viscosity_, voidageExponent_;
    std::vector<double> particleCoefficient_, cellCoefficient_;
    std::vector<Vector3> cellMomentum_;
};

}  // namespace rfb
