#include "paper_contact.h"

#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "atom.h"
#include "input.h"
#include "lammps.h"
#include "variable.h"

#ifndef RFB_CASES_COMMON_DIR
#error "RFB_CASES_COMMON_DIR must name cases/common (set in tests/integration/CMakeLists.txt)"
#endif

namespace rfbtest {

void includePaperContactLaw(LiggghtsSession& session, double half, double restitution)
{
    const std::string h = number(half);
    session.commands({"atom_style granular", "atom_modify map array sort 0 0", "boundary f f f",
                      "newton off", "communicate single vel yes", "units si",
                      "region box block -" + h + " " + h + " -" + h + " " + h + " -" + h + " " + h +
                          " units box",
                      "create_box 3 box", "neighbor 0.0005 bin", "neigh_modify delay 0"});
    if (restitution > 0.0) session.command("variable eOverride index " + number(restitution));
    const std::string dir = RFB_CASES_COMMON_DIR;
    // Input::file, as `include` from an input file does (Input::one only queues an include).
    session.runFile(dir + "/paper_dem.in");
    session.runFile(dir + "/contact_law.in");
}

double variable(LiggghtsSession& session, const std::string& name)
{
    std::vector<char> word(name.begin(), name.end());
    word.push_back('\0');
    LAMMPS_NS::Variable* variables = session.lmp->input->variable;
    const int index = variables->find(word.data());
    if (index < 0) throw std::runtime_error("no variable " + name);
    return variables->compute_equal(index);
}

void addPaperParticle(LiggghtsSession& session, int tag, const rfb::Vector3& x, const rfb::Vector3& v,
                      const rfb::Vector3& spin)
{
    session.command("create_atoms 1 single " + number(x.x) + " " + number(x.y) + " " + number(x.z) +
                    " units box");
    session.command("set atom " + std::to_string(tag) + " diameter ${d} density ${rho} vx " + number(v.x) +
                    " vy " + number(v.y) + " vz " + number(v.z));
    setAngularVelocity(session, tag, spin);
}

void setAngularVelocity(LiggghtsSession& session, int tag, const rfb::Vector3& spin)
{
    // LIGGGHTS 3.8's `set` has no omega keyword: write the particle's spin directly.
    LAMMPS_NS::Atom* atom = session.lmp->atom;
    const int i = atom->map(tag);
    if (i < 0 || i >= atom->nlocal) throw std::runtime_error("particle " + std::to_string(tag) + " not here");
    atom->omega[i][0] = spin.x;
    atom->omega[i][1] = spin.y;
    atom->omega[i][2] = spin.z;
}

rfb::Vector3 angularVelocity(const LiggghtsSession& session, int tag)
{
    LAMMPS_NS::Atom* atom = session.lmp->atom;
    const int i = atom->map(tag);
    if (i < 0 || i >= atom->nlocal) throw std::runtime_error("particle " + std::to_string(tag) + " not here");
    return {atom->omega[i][0], atom->omega[i][1], atom->omega[i][2]};
}

std::unique_ptr<std::ofstream> benchmarkCsv(const std::string& name, const std::string& header)
{
    const char* dir = std::getenv("RFB_BENCHMARK_OUT");
    if (!dir || !*dir) return nullptr;
    auto file = std::make_unique<std::ofstream>(std::string(dir) + "/" + name);
    if (!*file) throw std::runtime_error(std::string("cannot write ") + dir + "/" + name);
    file->precision(10);
    *file << header << "\n";
    return file;
}

}  // namespace rfbtest
