// Exact volumes of spheres cut by spheres and planes, for the void fraction (REV) method.
#pragma once

#include "thermalDEM/common/vec3.hpp"

#include <cstddef>
#include <vector>

namespace thermalDEM {
namespace exchange {

// The fluid side of a wall plane, {x : normal . (x - point) >= 0}, as the void fraction clips
// with it (geometry only; the DEM's wall with material and temperature is dem/walls.hpp's
// PlaneWall). normal need not be of unit length (it is normalised), but must not be zero.
struct HalfSpace
{
    Vec3 point;
    Vec3 normal;
};

// Particle spheres as plain arrays (no DEM class): n centres [m] and n radii [m].
struct SphereSet
{
    const Vec3* centre;
    const double* radius;
    std::size_t n;

    SphereSet(const Vec3* c, const double* r, std::size_t count) : centre(c), radius(r), n(count) {}
    SphereSet(const std::vector<Vec3>& c, const std::vector<double>& r);  // sizes must agree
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

// Volume of the part of sphere (centre x, radius R) that lies on the fluid side of every wall [m3].
//  - no wall cuts it: 4/3 pi R^3;
//  - one wall: the ball minus the cap beyond it (exact);
//  - two walls: the ball minus both caps plus the volume beyond both at once (non-zero only where
//    the sphere reaches the walls' intersection line), integrated as slices of circular segments;
//  - three or more (a box corner, or the seed's slab near its bottom): slices normal to one wall,
//    each an exact disc-polygon intersection area, integrated.
// Integrals by adaptive Simpson to 1e-10 of the ball's volume. Centres beyond a wall are allowed
// (the result may then be 0).
double clippedSphereVolume(const Vec3& x, double R, const std::vector<HalfSpace>& walls);

} // namespace exchange
} // namespace thermalDEM
