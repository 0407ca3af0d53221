// Cell location on the structured meshes of our cases, by index arithmetic (no search tree):
// the conventional bed is a Cartesian box, the rotating bed a cylindrical annulus.
//
// Conventions, the same on every rank: a point on an interior face belongs to the cell above
// it; a point on the last face of an axis belongs to the last cell; a point outside is -1
// (counted by the caller, never dropped silently). A periodic axis (the slices' cyclic front and
// back) has no outside: a coordinate beyond one end is taken modulo the axis' length, so that a
// piece of a particle that crosses the periodic face is deposited in the cells on the other side,
// as LIGGGHTS sees the particle's image there.
#pragma once

#include <vector>

#include "Vector3.h"

namespace rfb {

// Strictly increasing face coordinates along one axis (graded or uniform).
class GradedAxis {
public:
    explicit GradedAxis(std::vector<double> faces);
    static GradedAxis uniform(double lo, double hi, int cells);
    // Cells from lo to hi whose widths grow geometrically: last / first width = ratio.
    static GradedAxis graded(double lo, double hi, int cells, double ratio);

    int cells() const { return static_cast<int>(faces_.size()) - 1; }
    double face(int i) const { return faces_[i]; }
    int locate(double coordinate) const;  // -1 outside [first face, last face] unless periodic
    // The axis wraps: locate takes a coordinate outside modulo (last face - first face).
    GradedAxis& setPeriodic(bool periodic)
    {
        periodic_ = periodic;
        return *this;
    }
    bool periodic() const { return periodic_; }

private:
    std::vector<double> faces_;
    bool uniform_ = false;
    bool periodic_ = false;
};

// An interior (or periodic) face between two cells: its area over the distance between the
// cell centres, the coefficient of a two-point flux (VoidageSmoother).
struct GridFace {
    int a, b;
    double areaOverDistance;  // m
};

class StructuredGrid {
public:
    virtual ~StructuredGrid() = default;
    virtual int cellCount() const = 0;
    virtual int locate(const Vector3& point) const = 0;  // -1 outside
    virtual double cellVolume(int cell) const = 0;
    virtual Vector3 cellCentre(int cell) const = 0;
    // Every face between two different cells, once; boundary faces (walls, inlets, outlets) have
    // none. An axis marked periodic also joins its last cells to its first (Cartesian: x y z;
    // cylindrical: the axial direction; the angle always closes).
    virtual std::vector<GridFace> faces(const bool periodic[3]) const = 0;
};

class CartesianGrid : public StructuredGrid {
public:
    CartesianGrid(GradedAxis x, GradedAxis y, GradedAxis z);
    int cellCount() const override;
    int locate(const Vector3& point) const override;
    double cellVolume(int cell) const override;
    Vector3 cellCentre(int cell) const override;
    std::vector<GridFace> faces(const bool periodic[3]) const override;

private:
    GradedAxis x_, y_, z_;
};

// Annulus about `axis` through `origin`: radius r (graded), angle theta measured from
// `reference` (perpendicular to the axis, right-handed about it) in nTheta equal sectors,
// axial coordinate along the axis (from `origin`).
class CylindricalGrid : public StructuredGrid {
public:
    CylindricalGrid(const Vector3& origin, const Vector3& axis, const Vector3& reference,
                    GradedAxis radius, int nTheta, GradedAxis axial);
    int cellCount() const override;
    int locate(const Vector3& point) const override;
    double cellVolume(int cell) const override;
    Vector3 cellCentre(int cell) const override;
    std::vector<GridFace> faces(const bool periodic[3]) const override;  // periodic[2]: axial

private:
    Vector3 origin_, axis_, e1_, e2_;
    GradedAxis radius_;
    int nTheta_;
    GradedAxis axial_;
};

}  // namespace rfb
