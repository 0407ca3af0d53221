#include "style_registry.h"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "fix_cfd_force.h"
#include "fix_rotating_frame.h"
#include "fix_spray_coating.h"
#include "fix_stability_guard.h"
#include "fix_wall_gran_turning.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "neighbor_rfb.h"
#include "pair_gran_paper.h"

using LAMMPS_NS::Fix;
using LAMMPS_NS::LAMMPS;
using LAMMPS_NS::Modify;

namespace {

// Explicit-instantiation access idiom: PrivateMember<Tag, &Modify::fix_map> is explicitly
// instantiated below, which defines the friend get(Tag) returning the member pointer.
using FixCreatorFunction = Fix* (*)(LAMMPS*, int, char**);
using FixMap = std::map<std::string, FixCreatorFunction>;

struct ModifyFixMapTag {
    using type = FixMap* Modify::*;
    friend type get(ModifyFixMapTag);
};

template <typename Tag, typename Tag::type Member>
struct PrivateMember {
    friend typename Tag::type get(Tag) { return Member; }
};

template struct PrivateMember<ModifyFixMapTag, &Modify::fix_map>;

template <typename T>
Fix* createFix(LAMMPS* lmp, int narg, char** arg)
{
    return new T(lmp, narg, arg);
}

template <typename T>
LAMMPS_NS::Pair* createPair(LAMMPS* lmp)
{
    return new T(lmp);
}

FixMap* fixMap(LAMMPS* lmp)
{
    if (!lmp || !lmp->modify) return nullptr;
    return lmp->modify->*get(ModifyFixMapTag{});
}

std::vector<LAMMPS*>& trackedInstances()
{
    static std::vector<LAMMPS*> instances;
    return instances;
}

const char* const names[] = {"rotating/frame", "spray/coating", "cfd/force", "stability/guard", "wall/gran/turning",
                             nullptr};

}  // namespace

namespace rfb {

void registerStyles(LAMMPS* lmp)
{
    FixMap* map = fixMap(lmp);
    if (!map) return;
    (*map)["rotating/frame"] = &createFix<LAMMPS_NS::FixRotatingFrame>;
    (*map)["spray/coating"] = &createFix<LAMMPS_NS::FixSprayCoating>;
    (*map)["cfd/force"] = &createFix<LAMMPS_NS::FixCfdForce>;
    (*map)["stability/guard"] = &createFix<LAMMPS_NS::FixStabilityGuard>;
    (*map)["wall/gran/turning"] = &createFix<LAMMPS_NS::FixWallGranTurning>;
    // pair_style gran with the paper kernel: the stock style's name, which LIGGGHTS' fixes look for
    if (lmp->force && lmp->force->pair_map) (*lmp->force->pair_map)["gran"] = &createPair<LAMMPS_NS::PairGranPaper>;
    // the Neighbor with the faster granular build, while the instance's own has no list, no
    // request now or from a past run and was never built (just made, or made again by `clear`;
    // ncalls is not set before init, so it cannot tell). Its public settings come along: Update's
    // constructor set the skin of the units after the Neighbor was made (LAMMPS::create), and a
    // host may have run a neighbor command; the protected ones (neigh_modify binsize, exclude,
    // include) cannot be read here, so register before any neigh_modify (style_registry.h). Every
    // other object reaches it through lmp->neighbor, which Pointers holds by reference.
    LAMMPS_NS::Neighbor*& neighbor = lmp->neighbor;
    if (neighbor && !dynamic_cast<LAMMPS_NS::NeighborRfb*>(neighbor) && neighbor->nlist == 0 &&
        neighbor->nrequest == 0 && neighbor->old_nrequest == 0 && neighbor->ago == -1) {
        LAMMPS_NS::Neighbor* stock = neighbor;
        auto* ours = new LAMMPS_NS::NeighborRfb(lmp);
        ours->style = stock->style;
        ours->every = stock->every;
        ours->delay = stock->delay;
        ours->contactDistanceFactor = stock->contactDistanceFactor;
        ours->dist_check = stock->dist_check;
        ours->pgsize = stock->pgsize;
        ours->oneatom = stock->oneatom;
        ours->skin = stock->skin;
        delete stock;
        neighbor = ours;
    }
}

bool stylesRegistered(LAMMPS* lmp)
{
    FixMap* map = fixMap(lmp);
    return map && map->count("rotating/frame") && map->count("spray/coating") && map->count("cfd/force");
}

void trackInstance(LAMMPS* lmp)
{
    auto& list = trackedInstances();
    if (std::find(list.begin(), list.end(), lmp) == list.end()) list.push_back(lmp);
    registerStyles(lmp);
}

void untrackInstance(LAMMPS* lmp)
{
    auto& list = trackedInstances();
    list.erase(std::remove(list.begin(), list.end(), lmp), list.end());
}

void reregisterTrackedInstances()
{
    for (LAMMPS* lmp : trackedInstances())
        if (lmp->modify && !stylesRegistered(lmp)) registerStyles(lmp);
}

const char* const* styleNames() { return names; }

}  // namespace rfb
