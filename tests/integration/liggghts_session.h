// A LIGGGHTS instance in the test process, with our styles registered, and the paper's
// particles and contact law one call away.
#pragma once

#include <string>
#include <vector>

#include "Vector3.h"

namespace LAMMPS_NS {
class LAMMPS;
}

namespace rfbtest {

// Paper Tables 1-2.
constexpr double diameter = 2.0e-3, density = 1373.0, stiffness = 5000.0, restitution = 0.9;
constexpr double timeStep = 1.5e-5, vesselRadius = 0.06, vesselDepth = 0.051;
double omegaForG(double g);  // omega^2 R / 9.81 = g
double particleMass();

class LiggghtsSession {
public:
    // readsMeshes: the screen is /dev/null rather than none, since LIGGGHTS 3.8's STL reader
    // (InputMeshTri::meshtrifile, fix mesh/surface) writes to it unchecked and crashes on none.
    explicit LiggghtsSession(bool readsMeshes = false);
    ~LiggghtsSession();
    LiggghtsSession(const LiggghtsSession&) = delete;
    LiggghtsSession& operator=(const LiggghtsSession&) = delete;

    void command(const std::string& line);
    void commands(const std::vector<std::string>& lines);
    void runFile(const std::string& path);  // through Input::file, as liggghts does

    // Box of half-width `half` (m), one or two atom types, the paper's linear contact law
    // (hooke/stiffness, k_t = 2/7 k_n, damping from e by paper eq. 12), dt = 1.5e-5 s,
    // fix nve/sphere on all.
    void paperSetup(double half, const std::string& boundary = "f f f");
    // Only the contact law and time step (e.g. again after read_restart).
    // pairStyle: the pair_style line (default the stock gran with the paper's law).
    void paperContactLaw(const std::string& pairStyle = "");
    void addParticle(int tag, const rfb::Vector3& x, const rfb::Vector3& v);

    int count() const;
    rfb::Vector3 position(int tag) const;
    rfb::Vector3 velocity(int tag) const;
    void setVelocity(int tag, const rfb::Vector3& v);
    double fixScalar(const std::string& id) const;
    double fixVector(const std::string& id, int index) const;
    double fixPerAtom(const std::string& id, int tag, int column) const;

    LAMMPS_NS::LAMMPS* lmp = nullptr;
};

std::string temporaryPath(const std::string& name);
std::string number(double value);  // full precision, for input lines

}  // namespace rfbtest
