// Checks of the initial state, made by System::initialise(): every particle finite, with a
// positive radius and temperature, on the inner side of every plane wall, and no initial
// overlap larger than a fraction of the smaller radius. Each throws InputError naming the
// particle (by gid), the value and what would be valid.
#pragma once

#include "thermalDEM/dem/neighbour.hpp"
#include "thermalDEM/dem/particles.hpp"
#include "thermalDEM/dem/walls.hpp"

#include <vector>

namespace thermalDEM {

void validateParticles(const Particles& p, const std::vector<PlaneWall>& planes);

// One particle as Particles::add() receives it, before its mass and heat capacity are
// derived: a finite radius > 0 [m], a material density rho > 0 [kg/m3] and heat capacity
// cp > 0 [J/(kg K)] (each a divisor of 1/m, 1/I or 1/(m cp)).
void validateParticleInit(const ParticleInit& q, double rho, double cp);

// maxOverlap: largest allowed overlap / smaller radius [-]; nl built for p.
void validateOverlaps(const Particles& p, const NeighbourList& nl,
                      const std::vector<PlaneWall>& planes, double maxOverlap);

// A plane wall as given: finite point, non-zero normal (normalised on return).
PlaneWall validatedPlane(const PlaneWall& w);

// A triangle wall as given: every vertex index in range.
void validateMesh(const TriangleWall& w);

} // namespace thermalDEM
