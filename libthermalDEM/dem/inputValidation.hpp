// Checks of the initial state, made by System::initialise(): every particle finite, with a
// positive radius and a plausible temperature, on the inner side of every plane wall, and no
// initial overlap (with a particle, a plane or a triangle wall) larger than a fraction of the
// smaller radius. Each throws InputError naming the
// particle (by gid), the value and what would be valid.
#pragma once

#include "thermalDEM/dem/neighbour.hpp"
#include "thermalDEM/dem/particles.hpp"
#include "thermalDEM/dem/wallContacts.hpp"
#include "thermalDEM/dem/walls.hpp"

#include <vector>

namespace thermalDEM {

// The highest temperature a particle, a wall or the fluid may be given [K]. No solid is
// known to stay solid near it (the highest melting points, of refractory carbides such as
// TaC and HfC, are about 4200 K: Cedillos-Barraza et al. 2016), and an incompressible fluid
// with constant properties is no model of a gas that hot. A larger value is a typing error
// (1e300 once reached the fluid's linear solver as a floating-point exception).
constexpr double maxTemperature = 5000;

void validateParticles(const Particles& p, const std::vector<PlaneWall>& planes);

// One particle as Particles::add() receives it, before its mass and heat capacity are
// derived: a finite radius > 0 [m], a material density rho > 0 [kg/m3] and heat capacity
// cp > 0 [J/(kg K)] (each a divisor of 1/m, 1/I or 1/(m cp)).
void validateParticleInit(const ParticleInit& q, double rho, double cp);

// maxOverlap: largest allowed overlap / smaller radius [-] with another particle, a plane or
// a triangle wall (overlap r - distance to the nearest point of the triangle); nl and
// triangles (the wall candidate list of the triangles) built for p.
void validateOverlaps(const Particles& p, const NeighbourList& nl,
                      const std::vector<PlaneWall>& planes,
                      const std::vector<TriangleWall>& meshes, const WallList& triangles,
                      double maxOverlap);

// A plane wall as given: finite point, non-zero normal (normalised on return).
PlaneWall validatedPlane(const PlaneWall& w);

// A triangle wall as given: every vertex index in range.
void validateMesh(const TriangleWall& w);

} // namespace thermalDEM
