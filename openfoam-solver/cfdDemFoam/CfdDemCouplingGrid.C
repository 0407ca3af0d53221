// CfdDemCoupling, the mesh as a structured grid: the Cartesian or cylindrical grid the mesh was
// made as, recovered from the cell centres and checked cell by cell, and the voidage smoother on it.
#include "CfdDemCoupling.H"

#include <algorithm>

#include "CfdDemCouplingTools.H"
#include "StructuredGrid.h"
#include "VoidageSmoother.h"
#include "cyclicPolyPatch.H"

namespace
{

// Sorted distinct values of `values` gathered over all ranks, merged within `tolerance`.
std::vector<double> distinctValues(std::vector<double> values, double tolerance)
{
    using namespace Foam;
    List<scalarList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = scalarList(values.begin(), values.end());
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    values.clear();
    for (const scalarList& part : all) values.insert(values.end(), part.begin(), part.end());
    std::sort(values.begin(), values.end());
    std::vector<double> distinct;
    for (const double v : values)
    {
        if (distinct.empty() || v - distinct.back() > tolerance) distinct.push_back(v);
    }
    return distinct;
}

} // namespace

namespace Foam
{

void CfdDemCoupling::buildGrid(const dictionary& gridDict)
{
    const word type(gridDict.get<word>("type"));
    findPeriodicAxes(gridDict);
    const pointField& points = mesh_.points();
    const boundBox box(points, true);
    const scalar tolerance = 1e-9*box.mag();
    if (type == "cartesian")
    {
        std::vector<double> xs, ys, zs;
        for (const point& p : points) { xs.push_back(p.x()); ys.push_back(p.y()); zs.push_back(p.z()); }
        grid_.reset
        (
            new rfb::CartesianGrid
            (
                rfb::GradedAxis(distinctValues(xs, tolerance)).setPeriodic(periodic_[0]),
                rfb::GradedAxis(distinctValues(ys, tolerance)).setPeriodic(periodic_[1]),
                rfb::GradedAxis(distinctValues(zs, tolerance)).setPeriodic(periodic_[2])
            )
        );
    }
    else if (type == "cylindrical")
    {
        const vector origin(gridDict.get<vector>("origin"));
        vector axis(gridDict.get<vector>("axis"));
        axis /= mag(axis);
        vector e1(gridDict.get<vector>("reference"));
        e1 -= axis*(e1 & axis);
        e1 /= mag(e1);
        const vector e2(axis ^ e1);
        std::vector<double> rs, zs, thetas;
        for (const point& p : points)
        {
            const vector d(p - origin);
            const scalar a = d & e1, b = d & e2;
            rs.push_back(std::sqrt(a*a + b*b));
            zs.push_back(d & axis);
            scalar theta = std::atan2(b, a);
            if (theta < -0.5*tolerance/box.mag()) theta += constant::mathematical::twoPi;
            thetas.push_back(theta);
        }
        const std::vector<double> distinctTheta(distinctValues(thetas, 1e-9));
        int nTheta = static_cast<int>(distinctTheta.size());
        if (nTheta > 1 && constant::mathematical::twoPi - distinctTheta.back() < 1e-9) --nTheta;
        for (int j = 0; j < nTheta; ++j)
        {
            if (mag(distinctTheta[j] - j*constant::mathematical::twoPi/nTheta) > 1e-6)
            {
                FatalIOErrorInFunction(gridDict)
                    << "mesh points are not on " << nTheta << " equal sectors from 'reference' "
                    << e1 << ": the cylindrical grid does not describe this mesh" << exit(FatalIOError);
            }
        }
        grid_.reset
        (
            new rfb::CylindricalGrid
            (
                cfdDemTools::toRfb(origin), cfdDemTools::toRfb(axis), cfdDemTools::toRfb(e1),
                rfb::GradedAxis(distinctValues(rs, tolerance)), nTheta,
                rfb::GradedAxis(distinctValues(zs, tolerance)).setPeriodic(periodic_[2])
            )
        );
    }
    else
    {
        FatalIOErrorInFunction(gridDict)
            << "grid type " << type << " is unknown; valid: cartesian cylindrical" << exit(FatalIOError);
    }

    // Each structured cell must be exactly one mesh cell.
    const label nStructured = grid_->cellCount();
    structuredOfLocal_.assign(mesh_.nCells(), -1);
    localCellOfStructured_.setSize(nStructured, -1);
    ownerOfStructured_.setSize(nStructured, -1);
    label clashes = 0;
    forAll(mesh_.C(), celli)
    {
        const label s = grid_->locate(cfdDemTools::toRfb(mesh_.C()[celli]));
        if (s < 0 || localCellOfStructured_[s] >= 0) { ++clashes; continue; }
        localCellOfStructured_[s] = celli;
        structuredOfLocal_[celli] = s;
        ownerOfStructured_[s] = Pstream::myProcNo();
    }
    Pstream::listCombineGather(ownerOfStructured_, maxEqOp<label>());
    Pstream::listCombineScatter(ownerOfStructured_);
    reduce(clashes, sumOp<label>());
    const label missing = std::count(ownerOfStructured_.begin(), ownerOfStructured_.end(), -1);
    if (clashes || missing || nStructured != returnReduce(mesh_.nCells(), sumOp<label>()))
    {
        FatalIOErrorInFunction(gridDict)
            << "the " << type << " grid (" << nStructured << " cells) does not match the mesh ("
            << returnReduce(mesh_.nCells(), sumOp<label>()) << " cells): " << clashes
            << " cells unplaced, " << missing << " grid cells without a mesh cell" << exit(FatalIOError);
    }
    Info<< "cfdDemFoam: " << type << " grid of " << nStructured << " cells matches the mesh" << endl;
}

void CfdDemCoupling::findPeriodicAxes(const dictionary& gridDict)
{
    // periodic grid axes from the mesh's cyclic patches (the slices' front and back): the grid
    // wraps a coordinate across them, so that the divided voidage's parts of a particle at a
    // periodic face and the smoother's flux reach the cells on the other side
    for (bool& p : periodic_) p = false;
    const bool cylindrical = gridDict.get<word>("type") == "cylindrical";
    vector axis(cylindrical ? gridDict.get<vector>("axis") : vector(0, 0, 1));
    axis /= mag(axis);
    for (const polyPatch& patch : mesh_.boundaryMesh())
    {
        if (!isA<cyclicPolyPatch>(patch)) continue;
        const label faces = returnReduce(patch.size(), sumOp<label>());
        vector n(patch.size() ? vector(patch.faceNormals()[0]) : vector::zero);
        reduce(n, maxMagSqrOp<vector>());
        if (!faces) continue;
        n /= mag(n);
        int across = -1;
        if (cylindrical) { if (mag(n & axis) > 0.99) across = 2; }
        else { for (int d = 0; d < 3; ++d) if (mag(n[d]) > 0.99) across = d; }
        if (across < 0)
        {
            FatalIOErrorInFunction(gridDict)
                << "the cyclic patch " << patch.name() << " (normal " << n << ") is not across an axis of the "
                << gridDict.get<word>("type") << " grid: the voidage would not know where a particle's volume "
                << "goes across it" << exit(FatalIOError);
        }
        periodic_[across] = true;
    }
}

void CfdDemCoupling::buildSmoother(scalar length)
{
    smoother_.reset(new rfb::VoidageSmoother(*grid_, length, periodic_));
    Info<< "cfdDemFoam: voidage smoothed over " << length << " m (" << smoother_->steps()
        << " diffusion steps per coupling step, the whole grid on every rank)" << endl;
}

} // namespace Foam
