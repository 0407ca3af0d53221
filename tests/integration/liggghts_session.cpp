#include "liggghts_session.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include "ContactParameters.h"
#include "atom.h"
#include "fix.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "style_registry.h"

namespace rfbtest {

double omegaForG(double g) { return std::sqrt(g * 9.81 / vesselRadius); }
double particleMass() { return rfb::sphereMass(diameter, density); }

LiggghtsSession::LiggghtsSession(bool readsMeshes)
{
    // RFB_TEST_SCREEN=1 shows LIGGGHTS' output when a test needs debugging.
    const bool show = std::getenv("RFB_TEST_SCREEN") != nullptr;
    std::vector<std::string> words = {"liggghts", "-log", "none", "-echo", "none"};
    if (!show) { words.push_back("-screen"); words.push_back(readsMeshes ? "/dev/null" : "none"); }
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(&w[0]);
    lmp = new LAMMPS_NS::LAMMPS(static_cast<int>(argv.size()), argv.data(), MPI_COMM_WORLD);
    rfb::trackInstance(lmp);
}

LiggghtsSession::~LiggghtsSession()
{
    rfb::untrackInstance(lmp);
    delete lmp;
}

void LiggghtsSession::command(const std::string& line) { lmp->input->one(line.c_str()); }

void LiggghtsSession::commands(const std::vector<std::string>& lines)
{
    for (const auto& line : lines) command(line);
}

void LiggghtsSession::runFile(const std::string& path) { lmp->input->file(path.c_str()); }

void LiggghtsSession::paperSetup(double half, const std::string& boundary)
{
    std::ostringstream s;
    s.precision(17);
    commands({"atom_style granular", "atom_modify map array sort 0 0", "boundary " + boundary,
              "newton off", "communicate single vel yes", "units si"});
    s << "region box block " << -half << " " << half << " " << -half << " " << half << " " << -half
      << " " << half << " units box";
    command(s.str());
    // Boxes much larger than the particles (free-flight tests) get coarse neighbour bins.
    commands({"create_box 2 box", half > 0.2 ? "neighbor 0.1 bin" : "neighbor 0.0005 bin",
              "neigh_modify delay 0"});
    paperContactLaw();
}

void LiggghtsSession::paperContactLaw(const std::string& pairStyle)
{
    const double m = particleMass();
    // Two types: 1 = particles, 2 = walls. Damping per pair from its reduced mass (eq. 12).
    const double gammaPP = rfb::dampingFromRestitution(restitution, 0.5 * m, stiffness);
    const double gammaPW = rfb::dampingFromRestitution(restitution, m, stiffness);
    const double kt = 2.0 / 7.0 * stiffness;
    auto pair = [&](const char* name, double pp, double pw) {
        std::ostringstream c;
        c.precision(17);
        c << "fix " << name << " all property/global " << name << " peratomtypepair 2 " << pp << " "
          << pw << " " << pw << " " << pw;
        command(c.str());
    };
    pair("kn", stiffness, stiffness);
    pair("kt", kt, kt);
    pair("gamman_abs", gammaPP, gammaPW);
    pair("gammat_abs", gammaPP, gammaPW);
    pair("coefficientFriction", 0.32, 0.34);
    commands({pairStyle.empty() ? "pair_style gran model hooke/stiffness tangential history absolute_damping on"
                                : pairStyle,
              "pair_coeff * *"});
    std::ostringstream t;
    t.precision(17);
    t << "timestep " << timeStep;
    command(t.str());
}

void LiggghtsSession::addParticle(int tag, const rfb::Vector3& x, const rfb::Vector3& v)
{
    std::ostringstream s;
    s.precision(17);
    s << "create_atoms 1 single " << x.x << " " << x.y << " " << x.z << " units box";
    command(s.str());
    std::ostringstream p;
    p.precision(17);
    p << "set atom " << tag << " diameter " << diameter << " density " << density << " vx " << v.x
      << " vy " << v.y << " vz " << v.z;
    command(p.str());
}

int LiggghtsSession::count() const { return static_cast<int>(lmp->atom->natoms); }

namespace {
int localIndex(LAMMPS_NS::LAMMPS* lmp, int tag)
{
    const int i = lmp->atom->map(tag);
    if (i < 0 || i >= lmp->atom->nlocal) throw std::runtime_error("particle " + std::to_string(tag) + " not here");
    return i;
}
LAMMPS_NS::Fix* fixById(LAMMPS_NS::LAMMPS* lmp, const std::string& id)
{
    const int index = lmp->modify->find_fix(id.c_str());
    if (index < 0) throw std::runtime_error("no fix " + id);
    return lmp->modify->fix[index];
}
}  // namespace

rfb::Vector3 LiggghtsSession::position(int tag) const
{
    const double* x = lmp->atom->x[localIndex(lmp, tag)];
    return {x[0], x[1], x[2]};
}

rfb::Vector3 LiggghtsSession::velocity(int tag) const
{
    const double* v = lmp->atom->v[localIndex(lmp, tag)];
    return {v[0], v[1], v[2]};
}

void LiggghtsSession::setVelocity(int tag, const rfb::Vector3& v)
{
    double* w = lmp->atom->v[localIndex(lmp, tag)];
    w[0] = v.x; w[1] = v.y; w[2] = v.z;
}

double LiggghtsSession::fixScalar(const std::string& id) const { return fixById(lmp, id)->compute_scalar(); }

double LiggghtsSession::fixVector(const std::string& id, int index) const
{
    return fixById(lmp, id)->compute_vector(index);
}

double LiggghtsSession::fixPerAtom(const std::string& id, int tag, int column) const
{
    LAMMPS_NS::Fix* fix = fixById(lmp, id);
    return fix->array_atom[localIndex(lmp, tag)][column];
}

std::string number(double value)
{
    std::ostringstream s;
    s.precision(17);
    s << value;
    return s.str();
}

std::string temporaryPath(const std::string& name)
{
    const char* dir = std::getenv("RFB_TEST_TMP");
    return std::string(dir ? dir : "/tmp") + "/rfb_" + std::to_string(::getpid()) + "_" + name;
}

}  // namespace rfbtest
