// Exact volumes of spheres cut by spheres and planes, for the void fraction (REV) method.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace thermalDEM {
namespace exchange {

using Vector = std::array<double, 3>;

// A plane wall: the fluid is on the side the normal points to, {x : normal . (x - point) >= 0}.
// normal need not be of unit length (it is normalised), but must not be zero.
struct WallPlane
{
    Vector point;
    Vector normal;
};

// Particle spheres as plain arrays (no DEM class): n centres [m] and n radii [m].
struct SphereSet
{
    const Vector* centre;
    const double* radius;
    std::size_t n;

    SphereSet(const Vector* c, const double* r, std::size_t count) : centre(c), radius(r), n(count) {}
    SphereSet(const std::vector<Vector>& c, const std::vector<double>& r);  // sizes must agree
};

// Volume of a sphere of radius R: 4/3 pi R^3 [m3]
double ballVolume(double R);

// Volume of the cap of height h (0 <= h <= 2R, clamped) of a sphere of radius R:
//     pi h^2 (3R - h) / 3                                                              [m3]
double sphericalCapVolume(double R, double h);

// Volume of the intersection (lens) of spheres of radii R and r whose centres are c apart:
//     0                                  c >= R + r
//     4/3 pi min(R, r)^3                  c <= |R - r|
//     pi (R + r - c)^2 (c^2 + 2cr - 3r^2 + 2cR + 6rR - 3R^2) / (12 c)   otherwise     [m3]
// (e.g. Weisstein, "Sphere-Sphere Intersection", MathWorld).
double sphereSphereIntersectionVolume(double R, double r, double c);

// Volume of the part of sphere (centre x, radius R) that lies on the fluid side of every wall [m3]:
//     V = 4/3 pi R^3 - sum_w cap_w + sum_{w<v} V(beyond w and beyond v)
// The single caps are exact. The pair terms are the volume of the sphere beyond two walls at once
// (non-zero only where the sphere reaches the walls' intersection line), integrated as slices of
// circular segments to a relative accuracy of 1e-10 of the ball volume; so the result is exact
// (to that accuracy) wherever no point of the sphere lies beyond three walls at once. Beyond three
// walls (a box corner inside the sphere) the triple term is left out: V is then too large by the
// volume beyond all three walls (at most 1/8 of the ball for three orthogonal walls through the
// centre, in practice much less). Centres beyond a wall are allowed (the result may then be 0).
double clippedSphereVolume(const Vector& x, double R, const std::vector<WallPlane>& walls);

} // namespace exchange
} // namespace thermalDEM
