// Vector3: the small fixed-size vector algebra the frame and cone kernels need.
// Plain C++17, no engine header, so that the kernels can be unit-tested alone.
#pragma once

#include <cmath>

namespace rfb {

struct Vector3 {
    double x = 0.0, y = 0.0, z = 0.0;

    constexpr Vector3() = default;
    constexpr Vector3(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}

    constexpr Vector3 operator+(const Vector3& o) const { return {x + o.x, y + o.y, z + o.z}; }
    constexpr Vector3 operator-(const Vector3& o) const { return {x - o.x, y - o.y, z - o.z}; }
    constexpr Vector3 operator-() const { return {-x, -y, -z}; }
    constexpr Vector3 operator*(double s) const { return {x * s, y * s, z * s}; }
    constexpr Vector3 operator/(double s) const { return {x / s, y / s, z / s}; }
    Vector3& operator+=(const Vector3& o) { x += o.x; y += o.y; z += o.z; return *this; }
    Vector3& operator-=(const Vector3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
};

constexpr Vector3 operator*(double s, const Vector3& v) { return v * s; }
constexpr double dot(const Vector3& a, const Vector3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vector3 cross(const Vector3& a, const Vector3& b)
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vector3& a) { return std::sqrt(dot(a, a)); }

// Rotation of v by `angle` (right-handed) about the unit vector `axis` (Rodrigues' formula).
inline Vector3 rotate(const Vector3& v, const Vector3& axis, double angle)
{
    const double c = std::cos(angle), s = std::sin(angle);
    return v * c + cross(axis, v) * s + axis * (dot(axis, v) * (1.0 - c));
}

// A rotation matrix, precomputed once when the same rotation is applied to many vectors.
struct Rotation {
    double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

    static Rotation about(const Vector3& unitAxis, double angle)
    {
        const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
        const Vector3& a = unitAxis;
        Rotation r;
        r.m[0][0] = c + a.x * a.x * t;       r.m[0][1] = a.x * a.y * t - a.z * s; r.m[0][2] = a.x * a.z * t + a.y * s;
        r.m[1][0] = a.y * a.x * t + a.z * s; r.m[1][1] = c + a.y * a.y * t;       r.m[1][2] = a.y * a.z * t - a.x * s;
        r.m[2][0] = a.z * a.x * t - a.y * s; r.m[2][1] = a.z * a.y * t + a.x * s; r.m[2][2] = c + a.z * a.z * t;
        return r;
    }
    Vector3 apply(const Vector3& v) const
    {
        return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
                m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
                m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
    }
};

}  // namespace rfb
