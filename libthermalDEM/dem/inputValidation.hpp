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

// maxOverlap: largest allowed overlap / smaller radius [-]; nl built for p.
void validateOverlaps(const Particles& p, const NeighbourList& nl,
                      const std::vector<PlaneWall>& planes, double maxOverlap);

// A plane wall as given: finite point, non-zero normal (normalised on return).
PlaneWall validatedPlane(const PlaneWall& w);

// A triangle wall as given: every vertex index in range.
void validateMesh(const TriangleWall& w);

} // namespace thermalDEM
