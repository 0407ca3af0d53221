// The LIGGGHTS headers we compile against must describe the library we link
// (docs/dependencies.md#abi-rules):
// a class that is larger or smaller in libliggghts than in /usr/include/liggghts means our
// fixes read the wrong members. The library allocates its objects with the global operator
// new, which this test replaces to record each allocation's size; every object the library
// made must have exactly the size our compiler gives its class.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdlib>
#include <map>
#include <new>
#include <string>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_gravity.h"
#include "fix_nve_sphere.h"
#include "fix_property_atom.h"
#include "fix_property_global.h"
#include "fix_wall_gran.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "lammps.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "neighbor_rfb.h"
#include "output.h"
#include "timer.h"
#include "universe.h"
#include "update.h"
#include "variable.h"
#include "style_registry.h"

namespace {

bool recording = false;
std::map<const void*, std::size_t>* allocations = nullptr;

void remember(void* p, std::size_t size)
{
    if (!recording || !allocations) return;
    recording = false;  // the map allocates too
    (*allocations)[p] = size;
    recording = true;
}

std::size_t allocatedSize(const void* p)
{
    auto it = allocations->find(p);
    return it == allocations->end() ? 0 : it->second;
}

}  // namespace

void* operator new(std::size_t size)
{
    void* p = std::malloc(size ? size : 1);
    if (!p) throw std::bad_alloc();
    remember(p, size);
    return p;
}
void* operator new[](std::size_t size)
{
    void* p = std::malloc(size ? size : 1);
    if (!p) throw std::bad_alloc();
    remember(p, size);
    return p;
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

#define EXPECT_LIBRARY_SIZE(pointer, Class)                                                   \
    EXPECT_EQ(allocatedSize(pointer), sizeof(LAMMPS_NS::Class))                               \
        << #Class ": library allocated " << allocatedSize(pointer) << " bytes, header says "  \
        << sizeof(LAMMPS_NS::Class) << " (0 = pointer not found: LAMMPS layout differs)"

TEST(LiggghtsAbi, header_class_sizes_match_the_library)
{
    std::map<const void*, std::size_t> seen;
    allocations = &seen;
    recording = true;
    char arg0[] = "liggghts", arg1[] = "-log", arg2[] = "none", arg3[] = "-screen", arg4[] = "none";
    char* argv[] = {arg0, arg1, arg2, arg3, arg4};
    auto* lmp = new LAMMPS_NS::LAMMPS(5, argv, MPI_COMM_WORLD);
    // the library's own Neighbor, before registerStyles puts liggghts-rfb's (a class derived from
    // it, neighbor_rfb.h, which relies on this layout) in its place
    const std::size_t libraryNeighbor = allocatedSize(lmp->neighbor);
    const double unitsSkin = lmp->neighbor->skin;  // set by Update's constructor (lj units: 0.3)
    rfb::registerStyles(lmp);
    EXPECT_EQ(lmp->neighbor->skin, unitsSkin) << "the swap keeps the skin Update set";
    lmp->input->one("atom_style granular");
    lmp->input->one("region box block -1 1 -1 1 -1 1 units box");
    lmp->input->one("create_box 1 box");
    lmp->input->one("fix integrate all nve/sphere");
    lmp->input->one("fix g all gravity 9.81 vector 0 0 -1");
    lmp->input->one("fix kn all property/global kn peratomtypepair 1 5000");
    lmp->input->one("fix frame all rotating/frame omega 0 1 0");
    lmp->input->one("fix spray all spray/coating cone apex 0 0 0 axis 0 0 1 height 0.05 halfangle 30");
    // the base of our fix wall/gran/turning (fix_wall_gran_turning.h)
    lmp->input->one("fix wall all wall/gran model hooke/stiffness tangential history primitive type 1 zplane -0.5");
    recording = false;

    EXPECT_LIBRARY_SIZE(lmp->memory, Memory);
    EXPECT_LIBRARY_SIZE(lmp->error, Error);
    EXPECT_LIBRARY_SIZE(lmp->universe, Universe);
    EXPECT_LIBRARY_SIZE(lmp->input, Input);
    EXPECT_LIBRARY_SIZE(lmp->atom, Atom);
    EXPECT_LIBRARY_SIZE(lmp->update, Update);
    EXPECT_EQ(libraryNeighbor, sizeof(LAMMPS_NS::Neighbor))
        << "Neighbor: library allocated " << libraryNeighbor << " bytes, header says " << sizeof(LAMMPS_NS::Neighbor);
    EXPECT_NE(dynamic_cast<LAMMPS_NS::NeighborRfb*>(lmp->neighbor), nullptr) << "registerStyles installs NeighborRfb";
    EXPECT_LIBRARY_SIZE(lmp->domain, Domain);
    EXPECT_LIBRARY_SIZE(lmp->force, Force);
    EXPECT_LIBRARY_SIZE(lmp->modify, Modify);
    EXPECT_LIBRARY_SIZE(lmp->group, Group);
    EXPECT_LIBRARY_SIZE(lmp->output, Output);
    EXPECT_LIBRARY_SIZE(lmp->timer, Timer);
    EXPECT_LIBRARY_SIZE(lmp->input->variable, Variable);
    LAMMPS_NS::Modify* modify = lmp->modify;
    EXPECT_LIBRARY_SIZE(modify->fix[modify->find_fix("integrate")], FixNVESphere);
    EXPECT_LIBRARY_SIZE(modify->fix[modify->find_fix("g")], FixGravity);
    EXPECT_LIBRARY_SIZE(modify->fix[modify->find_fix("kn")], FixPropertyGlobal);
    EXPECT_LIBRARY_SIZE(modify->fix[modify->find_fix("spray_coating")], FixPropertyAtom);
    EXPECT_LIBRARY_SIZE(modify->fix[modify->find_fix("wall")], FixWallGran);
    // Our own fixes were created by our code, through the library's Modify: their ids and
    // styles, read through the header layout of Fix, must be what the library stored.
    EXPECT_STREQ(modify->fix[modify->find_fix("frame")]->style, "rotating/frame");
    EXPECT_STREQ(modify->fix[modify->find_fix("spray")]->style, "spray/coating");
    delete lmp;
    allocations = nullptr;
}
