// Walls: infinite planes and triangulated surfaces given by the caller (e.g. the solver's wall
// patches). A particle touches a wall through the same Hertz-Mindlin law with the wall's
// material; a rigid wall does not deform (its modulus drops out of E*). A wall either has a
// fixed temperature (particle-wall conduction H = 2 lambda_h a) or is adiabatic.
#pragma once

#include "thermalDEM/common/vec3.hpp"

#include <array>
#include <string>
#include <vector>

namespace thermalDEM {

struct WallThermal
{
    bool adiabatic = true;
    double T = 293.15;          // [K], used when !adiabatic
};

struct PlaneWall
{
    std::string name;
    Vec3 point;                 // any point of the plane [m]
    Vec3 normal{0, 0, 1};       // points into the domain (normalised on add)
    int material = 0;
    bool rigid = false;
    WallThermal thermal;
};

struct TriangleWall
{
    std::string name;
    std::vector<Vec3> vertices;                     // [m]
    std::vector<std::array<int, 3>> triangles;      // vertex indices
    int material = 0;
    bool rigid = false;
    WallThermal thermal;
};

// Closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

// Signed distance of p from the plane, positive on the side the normal points to.
inline double signedDistance(const PlaneWall& w, const Vec3& p) { return dot(p - w.point, w.normal); }

} // namespace thermalDEM
