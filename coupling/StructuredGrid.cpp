#include "StructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rfb {

GradedAxis::GradedAxis(std::vector<double> faces) : faces_(std::move(faces))
{
    if (faces_.size() < 2) throw std::invalid_argument("an axis needs at least one cell");
    for (size_t i = 1; i < faces_.size(); ++i)
        if (!(faces_[i] > faces_[i - 1])) throw std::invalid_argument("axis faces must increase strictly");
}

GradedAxis GradedAxis::uniform(double lo, double hi, int cells)
{
    if (cells < 1) throw std::invalid_argument("an axis needs at least one cell");
    std::vector<double> faces(cells + 1);
    for (int i = 0; i <= cells; ++i) faces[i] = lo + (hi - lo) * i / cells;
    faces[cells] = hi;
    GradedAxis axis(std::move(faces));
    axis.uniform_ = true;
    return axis;
}

GradedAxis GradedAxis::graded(double lo, double hi, int cells, double ratio)
{
    if (cells < 1 || !(ratio > 0.0)) throw std::invalid_argument("graded axis needs cells >= 1 and ratio > 0");
    if (cells == 1 || ratio == 1.0) return uniform(lo, hi, cells);
    // widths w_i = w_0 q^i with q^(cells - 1) = ratio (blockMesh's simpleGrading convention)
    const double q = std::pow(ratio, 1.0 / (cells - 1));
    const double first = (hi - lo) * (q - 1.0) / (std::pow(q, cells) - 1.0);
    std::vector<double> faces(cells + 1);
    faces[0] = lo;
    double width = first;
    for (int i = 1; i < cells; ++i, width *= q) faces[i] = faces[i - 1] + width;
    faces[cells] = hi;
    return GradedAxis(std::move(faces));
}

int GradedAxis::locate(double coordinate) const
{
    const double lo = faces_.front(), hi = faces_.back();
    if (periodic_ && std::isfinite(coordinate) && (coordinate < lo || coordinate > hi)) {
        const double length = hi - lo;
        coordinate = lo + (coordinate - lo) - length * std::floor((coordinate - lo) / length);
        if (!(coordinate < hi)) coordinate = lo;  // rounding of a point a whole length away
    }
    if (!(coordinate >= lo && coordinate <= hi)) return -1;  // also rejects NaN
    const int n = cells();
    if (coordinate == hi) return n - 1;
    if (uniform_) {
        int i = static_cast<int>((coordinate - lo) / (hi - lo) * n);
        // Index arithmetic can be one off at a face: settle against the stored faces.
        i = std::min(std::max(i, 0), n - 1);
        while (i > 0 && coordinate < faces_[i]) --i;
        while (i < n - 1 && coordinate >= faces_[i + 1]) ++i;
        return i;
    }
    return static_cast<int>(std::upper_bound(faces_.begin(), faces_.end(), coordinate) - faces_.begin()) - 1;
}

CartesianGrid::CartesianGrid(GradedAxis x, GradedAxis y, GradedAxis z)
    : x_(std::move(x)), y_(std::move(y)), z_(std::move(z))
{
}

int CartesianGrid::cellCount() const { return x_.cells() * y_.cells() * z_.cells(); }

int CartesianGrid::locate(const Vector3& p) const
{
    const int i = x_.locate(p.x), j = y_.locate(p.y), k = z_.locate(p.z);
    if (i < 0 || j < 0 || k < 0) return -1;
    return i + x_.cells() * (j + y_.cells() * k);
}

double CartesianGrid::cellVolume(int cell) const
{
    const int i = cell % x_.cells(), j = (cell / x_.cells()) % y_.cells(), k = cell / (x_.cells() * y_.cells());
    return (x_.face(i + 1) - x_.face(i)) * (y_.face(j + 1) - y_.face(j)) * (z_.face(k + 1) - z_.face(k));
}

Vector3 CartesianGrid::cellCentre(int cell) const
{
    const int i = cell % x_.cells(), j = (cell / x_.cells()) % y_.cells(), k = cell / (x_.cells() * y_.cells());
    return {0.5 * (x_.face(i) + x_.face(i + 1)), 0.5 * (y_.face(j) + y_.face(j + 1)),
            0.5 * (z_.face(k) + z_.face(k + 1))};
}

CylindricalGrid::CylindricalGrid(const Vector3& origin, const Vector3& axis, const Vector3& reference,
                                 GradedAxis radius, int nTheta, GradedAxis axial)
    : origin_(origin), radius_(std::move(radius)), nTheta_(nTheta), axial_(std::move(axial))
{
    if (nTheta < 1) throw std::invalid_argument("nTheta must be >= 1");
    if (!(norm(axis) > 0.0)) throw std::invalid_argument("cylinder axis has zero length");
    axis_ = axis / norm(axis);
    e1_ = reference - axis_ * dot(reference, axis_);
    if (!(norm(e1_) > 0.0)) throw std::invalid_argument("reference direction is parallel to the axis");
    e1_ = e1_ / norm(e1_);
    e2_ = cross(axis_, e1_);
}

int CylindricalGrid::cellCount() const { return radius_.cells() * nTheta_ * axial_.cells(); }

int CylindricalGrid::locate(const Vector3& p) const
{
    const Vector3 d = p - origin_;
    const double a = dot(d, e1_), b = dot(d, e2_);
    const int i = radius_.locate(std::sqrt(a * a + b * b));
    const int k = axial_.locate(dot(d, axis_));
    if (i < 0 || k < 0) return -1;
    double theta = std::atan2(b, a);  // (-pi, pi]
    if (theta < 0.0) theta += 2.0 * M_PI;
    int j = static_cast<int>(theta / (2.0 * M_PI) * nTheta_);
    if (j >= nTheta_) j = nTheta_ - 1;  // theta rounding up to exactly 2 pi
    return i + radius_.cells() * (j + nTheta_ * k);
}

double CylindricalGrid::cellVolume(int cell) const
{
    const int nr = radius_.cells();
    const int i = cell % nr, k = cell / (nr * nTheta_);
    const double r0 = radius_.face(i), r1 = radius_.face(i + 1);
    return 0.5 * (r1 * r1 - r0 * r0) * (2.0 * M_PI / nTheta_) * (axial_.face(k + 1) - axial_.face(k));
}

Vector3 CylindricalGrid::cellCentre(int cell) const
{
    const int nr = radius_.cells();
    const int i = cell % nr, j = (cell / nr) % nTheta_, k = cell / (nr * nTheta_);
    const double r = 0.5 * (radius_.face(i) + radius_.face(i + 1));
    const double theta = (j + 0.5) * 2.0 * M_PI / nTheta_;
    const double z = 0.5 * (axial_.face(k) + axial_.face(k + 1));
    return origin_ + e1_ * (r * std::cos(theta)) + e2_ * (r * std::sin(theta)) + axis_ * z;
}

namespace {
double width(const GradedAxis& a, int i) { return a.face(i + 1) - a.face(i); }
double centre(const GradedAxis& a, int i) { return 0.5 * (a.face(i) + a.face(i + 1)); }
// Distance between the centres of cells i and i + 1 along an axis (the last and the first for a
// periodic closure: half of each width).
double spacing(const GradedAxis& a, int i)
{
    return i + 1 < a.cells() ? centre(a, i + 1) - centre(a, i) : 0.5 * (width(a, i) + width(a, 0));
}
}  // namespace

std::vector<GridFace> CartesianGrid::faces(const bool periodic[3]) const
{
    const GradedAxis* axes[3] = {&x_, &y_, &z_};
    const int n[3] = {x_.cells(), y_.cells(), z_.cells()};
    std::vector<GridFace> out;
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i) {
                const int ijk[3] = {i, j, k};
                const int cell = i + n[0] * (j + n[1] * k);
                for (int d = 0; d < 3; ++d) {
                    const bool last = ijk[d] + 1 == n[d];
                    if (last && (!periodic[d] || n[d] < 2)) continue;
                    int next[3] = {i, j, k};
                    next[d] = last ? 0 : ijk[d] + 1;
                    const double area = width(*axes[(d + 1) % 3], ijk[(d + 1) % 3]) * width(*axes[(d + 2) % 3], ijk[(d + 2) % 3]);
                    out.push_back({cell, next[0] + n[0] * (next[1] + n[1] * next[2]), area / spacing(*axes[d], ijk[d])});
                }
            }
    return out;
}

std::vector<GridFace> CylindricalGrid::faces(const bool periodic[3]) const
{
    const int nr = radius_.cells(), nz = axial_.cells();
    const double dtheta = 2.0 * M_PI / nTheta_;
    auto index = [&](int i, int j, int k) { return i + nr * (j + nTheta_ * k); };
    std::vector<GridFace> out;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < nTheta_; ++j)
            for (int i = 0; i < nr; ++i) {
                const double dz = width(axial_, k), dr = width(radius_, i), rc = centre(radius_, i);
                if (i + 1 < nr)  // radial face at r_{i+1}
                    out.push_back({index(i, j, k), index(i + 1, j, k),
                                   radius_.face(i + 1) * dtheta * dz / spacing(radius_, i)});
                if (nTheta_ > 1)  // the angle closes: sector j to j + 1, the last to the first
                    out.push_back({index(i, j, k), index(i, (j + 1) % nTheta_, k), dr * dz / (rc * dtheta)});
                if (k + 1 < nz || (periodic[2] && nz > 1))
                    out.push_back({index(i, j, k), index(i, j, (k + 1) % nz),
                                   0.5 * (radius_.face(i + 1) * radius_.face(i + 1) - radius_.face(i) * radius_.face(i)) *
                                       dtheta / spacing(axial_, k)});
            }
    return out;
}

}  // namespace rfb
