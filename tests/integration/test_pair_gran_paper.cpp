// pair_style gran's paper kernel and neighbour build (liggghts-rfb) against LIGGGHTS' own loop and
// build (kernel stock lists stock) with the paper's law: the same bed to the bit, the same lists
// entry for entry, the kernel and the build really used, restarts, other models left alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "atom.h"
#include "force.h"
#include "lammps.h"
#include "liggghts_session.h"
#include "neigh_list.h"
#include "neighbor_rfb.h"
#include "pair_gran_paper.h"

using rfb::Vector3;
using rfbtest::LiggghtsSession;

namespace {

const char* paperKernel = "pair_style gran model hooke/stiffness tangential history absolute_damping on";
const char* stockKernel =
    "pair_style gran model hooke/stiffness tangential history absolute_damping on kernel stock lists stock";

// Uniform numbers in [0, 1) from a fixed seed (a linear congruential generator): the same beds on
// every machine.
struct Uniform {
    unsigned seed;
    double operator()() { seed = seed * 1103515245u + 12345u; return (seed >> 8) / 16777216.0; }
};

// The pile's five walls, the integrator and 10 G (again after read_restart: fixes are not kept).
void pileBoxAndGravity(LiggghtsSession& session)
{
    std::vector<std::string> lines;
    for (const char* plane : {"xplane -0.009", "xplane 0.009", "yplane -0.009", "yplane 0.009", "zplane -0.0095"})
        lines.push_back(std::string("fix w") + std::to_string(lines.size()) +
                        " all wall/gran model hooke/stiffness tangential history primitive type 2 " + plane +
                        " absolute_damping on");
    lines.push_back("fix integrate all nve/sphere");
    lines.push_back("fix grav all gravity 98.1 vector 0 0 -1");
    session.commands(lines);
}

// A dense, sliding, spinning pile: 288 particles dropped at 10 G into a 2 cm box with walls,
// shaken by random initial velocities; after 0.06 s most of them touch several others.
void makePile(LiggghtsSession& session, bool paper, bool absoluteDamping = true)
{
    session.paperSetup(0.011);
    if (absoluteDamping) {
        session.commands({paper ? paperKernel : stockKernel, "pair_coeff * *"});
    } else {
        // damping per unit reduced mass (1/s): the kernel's other branch
        session.commands({"fix gn all property/global gamman peratomtypepair 2 40 40 40 40",
                          "fix gt all property/global gammat peratomtypepair 2 40 40 40 40",
                          std::string("pair_style gran model hooke/stiffness tangential history") +
                              (paper ? "" : " kernel stock lists stock"),
                          "pair_coeff * *"});
    }
    Uniform uniform{777u};
    int tag = 1;
    for (int k = 0; k < 8; ++k)
        for (int j = 0; j < 6; ++j)
            for (int i = 0; i < 6; ++i) {
                const Vector3 x{-0.007 + 0.0028 * i + 0.0004 * (uniform() - 0.5),
                                -0.007 + 0.0028 * j + 0.0004 * (uniform() - 0.5), -0.008 + 0.0024 * k};
                session.addParticle(tag++, x, {0.6 * (uniform() - 0.5), 0.6 * (uniform() - 0.5), 0.6 * (uniform() - 0.5)});
            }
    pileBoxAndGravity(session);
}

std::vector<double> state(LiggghtsSession& session)
{
    std::vector<double> s;
    for (int tag = 1; tag <= session.count(); ++tag) {
        const Vector3 x = session.position(tag), v = session.velocity(tag);
        for (double value : {x.x, x.y, x.z, v.x, v.y, v.z}) s.push_back(value);
    }
    return s;
}

int differences(const std::vector<double>& a, const std::vector<double>& b)
{
    int n = a.size() == b.size() ? 0 : 1;
    for (size_t k = 0; k < a.size() && k < b.size(); ++k) n += a[k] != b[k];
    return n;
}

LAMMPS_NS::PairGranPaper* kernel(LiggghtsSession& session)
{
    return dynamic_cast<LAMMPS_NS::PairGranPaper*>(session.lmp->force->pair);
}

LAMMPS_NS::NeighborRfb* neighbor(LiggghtsSession& session)
{
    return dynamic_cast<LAMMPS_NS::NeighborRfb*>(session.lmp->neighbor);
}

// The pair style's list as the pair loop reads it: per atom (by tag) its neighbours' tags, their
// contact flags and contact history, in list order.
std::vector<std::vector<double>> listEntries(LiggghtsSession& session)
{
    LAMMPS_NS::PairGranPaper* pair = kernel(session);
    LAMMPS_NS::NeighList* list = pair->list;
    LAMMPS_NS::NeighList* history = pair->listgranhistory;
    const int dnum = history ? history->dnum : 0;
    std::vector<std::vector<double>> entries(session.count() + 1);
    int* tag = session.lmp->atom->tag;
    for (int ii = 0; ii < list->inum; ++ii) {
        const int i = list->ilist[ii];
        std::vector<double>& e = entries.at(tag[i]);
        e.push_back(ii);  // the list's order of the atoms too
        for (int m = 0; m < list->numneigh[i]; ++m) {
            e.push_back(tag[list->firstneigh[i][m]]);
            if (!history) continue;
            e.push_back(history->firstneigh[i][m]);
            for (int d = 0; d < dnum; ++d) e.push_back(history->firstdouble[i][m * dnum + d]);
        }
    }
    return entries;
}

}  // namespace

TEST(PairGranPaper, same_bed_as_the_stock_loop_to_the_bit)
{
    // Positions and velocities of every particle after 4000 steps of a pile with sticking and
    // sliding contacts (both branches of the Coulomb cap), new and broken contacts and
    // neighbour-list builds: a single different rounding anywhere would grow into a difference.
    LiggghtsSession stock, paper;
    makePile(stock, false);
    makePile(paper, true);
    stock.command("run 4000");
    paper.command("run 4000");
    ASSERT_NE(kernel(paper), nullptr);
    ASSERT_NE(kernel(stock), nullptr);
    EXPECT_EQ(differences(state(stock), state(paper)), 0);
    EXPECT_EQ(kernel(stock)->fastCalls(), 0);  // kernel stock: LIGGGHTS' own loop every step
    // the specialised loop did the work: the stock one only where thermo asked for the virial
    EXPECT_GE(kernel(paper)->fastCalls(), 3990);
    EXPECT_LE(kernel(paper)->stockCalls(), 4);
    EXPECT_EQ(paper.count(), 288);
    // and the lists came from NeighborRfb's build in the one, from LIGGGHTS' in the other
    ASSERT_NE(neighbor(paper), nullptr);
    ASSERT_NE(neighbor(stock), nullptr);
    EXPECT_GE(neighbor(paper)->fastBuilds(), 10);
    EXPECT_EQ(neighbor(paper)->stockBuilds(), 0);
    EXPECT_EQ(neighbor(stock)->fastBuilds() + neighbor(stock)->stockBuilds(), 0);
}

TEST(PairGranPaper, neighbour_build_gives_the_stock_lists_entry_for_entry)
{
    // Both builds from the same pile at the same step, every list compared: the neighbours in the
    // stock order, the contact flags, the shear history carried over from the partners.
    LiggghtsSession stock, paper;
    makePile(stock, true);
    makePile(paper, true);
    size_t mostTouching = 0;
    stock.command("pair_style gran model hooke/stiffness tangential history absolute_damping on lists stock");
    stock.command("pair_coeff * *");
    for (int k = 0; k < 6; ++k) {
        stock.command("run 500");
        paper.command("run 500");
        ASSERT_EQ(differences(state(stock), state(paper)), 0) << "after " << 500 * (k + 1) << " steps";
        const auto a = listEntries(stock), b = listEntries(paper);
        size_t pairs = 0, touching = 0;
        for (size_t t = 1; t < a.size(); ++t) {
            ASSERT_EQ(a[t], b[t]) << "atom " << t << " after " << 500 * (k + 1) << " steps";
            pairs += a[t].size();
        }
        const size_t stride = 2 + kernel(paper)->listgranhistory->dnum;  // tag, flag, history
        for (size_t t = 1; t < b.size(); ++t)
            for (size_t m = 2; m < b[t].size(); m += stride) touching += b[t][m] != 0.0;
        EXPECT_GT(pairs, 288u * 5) << "a pile with neighbours";
        mostTouching = std::max(mostTouching, touching);
        std::printf("after %d steps: %zu list entries, %zu pairs flagged in contact\n", 500 * (k + 1), pairs, touching);
    }
    EXPECT_GT(mostTouching, 200u) << "contacts with history carried over";
    EXPECT_EQ(neighbor(stock)->fastBuilds(), 0);
    EXPECT_GE(neighbor(paper)->fastBuilds(), 10);
}


TEST(PairGranPaper, neighbour_build_across_periodic_faces_gives_the_stock_lists)
{
    // A layer periodic in x and y, filled wall to wall (2.2 mm apart, so the pairs across the
    // periodic faces are in the lists from the start), falling onto a floor at 10 G: neighbours
    // that are periodic images (ghosts), compared with LIGGGHTS' build list for list.
    auto layer = [](LiggghtsSession& session, const char* lists) {
        session.paperSetup(0.011, "p p f");
        session.commands({std::string("pair_style gran model hooke/stiffness tangential history absolute_damping on lists ") + lists,
                          "pair_coeff * *"});
        Uniform uniform{4242u};
        int tag = 1;
        for (int k = 0; k < 4; ++k)
            for (int j = 0; j < 10; ++j)
                for (int i = 0; i < 10; ++i)
                    session.addParticle(tag++, {-0.0099 + 0.0022 * i, -0.0099 + 0.0022 * j, -0.0085 + 0.0024 * k},
                                        {0.6 * (uniform() - 0.5), 0.6 * (uniform() - 0.5), 0.6 * (uniform() - 0.5)});
        session.commands({"fix floor all wall/gran model hooke/stiffness tangential history primitive type 2 zplane -0.0095 "
                          "absolute_damping on",
                          "fix integrate all nve/sphere", "fix grav all gravity 98.1 vector 0 0 -1"});
    };
    LiggghtsSession stock, paper;
    layer(stock, "stock");
    layer(paper, "fast");
    for (int k = 0; k < 4; ++k) {
        stock.command("run 500");
        paper.command("run 500");
        ASSERT_EQ(differences(state(stock), state(paper)), 0) << "after " << 500 * (k + 1) << " steps";
        const auto a = listEntries(stock), b = listEntries(paper);
        for (size_t t = 1; t < a.size(); ++t) ASSERT_EQ(a[t], b[t]) << "atom " << t << " after " << 500 * (k + 1) << " steps";
    }
    // ghosts: the local atoms' neighbours include indices beyond nlocal
    LAMMPS_NS::NeighList* list = kernel(paper)->list;
    int ghosts = 0;
    for (int ii = 0; ii < list->inum; ++ii)
        for (int m = 0; m < list->numneigh[list->ilist[ii]]; ++m) ghosts += list->firstneigh[list->ilist[ii]][m] >= paper.lmp->atom->nlocal;
    EXPECT_GT(ghosts, 20) << "pairs across the periodic faces";
    EXPECT_GE(neighbor(paper)->fastBuilds(), 4);
    EXPECT_EQ(neighbor(stock)->fastBuilds(), 0);
}

TEST(PairGranPaper, lists_keyword_holds_from_run_to_run)
{
    // A new pair_style between runs (the same requests for init, maybe the same address): the
    // build follows its lists keyword each time.
    LiggghtsSession session;
    makePile(session, true);
    session.command("run 500");
    const auto fast = neighbor(session)->fastBuilds();
    EXPECT_GE(fast, 2);
    session.commands({"pair_style gran model hooke/stiffness tangential history absolute_damping on lists stock",
                      "pair_coeff * *", "run 500"});
    EXPECT_EQ(neighbor(session)->fastBuilds(), fast) << "lists stock: LIGGGHTS' build";
    session.commands({paperKernel, "pair_coeff * *", "run 500"});
    EXPECT_GT(neighbor(session)->fastBuilds(), fast) << "lists fast again";
    EXPECT_EQ(neighbor(session)->stockBuilds(), 0);
}

TEST(PairGranPaper, same_bed_without_absolute_damping)
{
    LiggghtsSession stock, paper;
    makePile(stock, false, false);
    makePile(paper, true, false);
    stock.command("run 3000");
    paper.command("run 3000");
    EXPECT_EQ(differences(state(stock), state(paper)), 0);
    EXPECT_GE(kernel(paper)->fastCalls(), 2990);
}

TEST(PairGranPaper, restarted_run_continues_bit_identically)
{
    const std::string file = rfbtest::temporaryPath("gran_paper.restart");
    std::vector<double> straight;
    {
        LiggghtsSession session;
        makePile(session, true);
        session.commands({"run 1500", "write_restart " + file, "run 1500"});
        straight = state(session);
    }
    LiggghtsSession resumed;
    resumed.commands({"atom_style granular", "atom_modify map array sort 0 0", "newton off",
                      "communicate single vel yes", "units si", "read_restart " + file,
                      "neighbor 0.0005 bin", "neigh_modify delay 0"});
    resumed.paperContactLaw(paperKernel);
    pileBoxAndGravity(resumed);
    resumed.command("run 1500");
    std::remove(file.c_str());
    ASSERT_NE(kernel(resumed), nullptr);
    EXPECT_EQ(differences(straight, state(resumed)), 0);
}

TEST(PairGranPaper, other_models_run_the_stock_loop)
{
    // A law the kernel does not compute (Hertz here): the stock loop, every step.
    LiggghtsSession session;
    session.paperSetup(0.011);
    session.commands({"fix Y all property/global youngsModulus peratomtype 1e7 1e7",
                      "fix P all property/global poissonsRatio peratomtype 0.3 0.3",
                      "fix e all property/global coefficientRestitution peratomtypepair 2 0.9 0.9 0.9 0.9",
                      "pair_style gran model hertz tangential history", "pair_coeff * *"});
    session.addParticle(1, {0, 0, 0}, {0.1, 0, 0});
    session.addParticle(2, {0.0021, 0, 0}, {-0.1, 0, 0});
    session.commands({"fix integrate all nve/sphere", "run 200"});
    ASSERT_NE(kernel(session), nullptr);
    EXPECT_EQ(kernel(session)->fastCalls(), 0);
    EXPECT_GE(kernel(session)->stockCalls(), 200);
}
