// Local void fraction around each particle by the seed's REV method (Al-Arkawazi, Marie,
// Benhabib & Coorevits 2017): a sphere of radius r_REV (the Representative Elementary Volume)
// centred on each particle i,
//
//     eps_i = 1 - (sum_j V(REV_i intersect particle_j)) / V(REV_i),
//
// the particle itself included, partly-inside particles counted by their exact lens volume
// (exchange/sphereGeometry.hpp).
//
// Walls: the REV is clipped at every wall plane, i.e. V(REV_i) is the REV's volume on the
// fluid side of all walls (clippedSphereVolume: closed form for one wall, integrated to 1e-10 of
// the ball for two or more walls, e.g. at edges and corners, see there). Particles are restricted to the fluid side the same way: a particle that
// overlaps a wall (soft-contact overlap) counts V(particle on the fluid side), exact when the
// particle lies wholly inside the REV; for a particle that is both partly inside the REV and
// cut by a wall, its lens volume is scaled by its fluid-side fraction (approximation: assumes
// the cut-off part is spread evenly; the cut-off part is an overlap of order 1e-3 of the volume).
//
// Overlapping particles are counted twice in their overlap (sum of volumes, not of the union);
// with DEM overlaps of order 1e-3 d this is negligible. eps_i is clipped to [0, 1].
//
// Cost: O(N) with a uniform cell list of cell size r_REV + r_max, built per call.
#pragma once

#include "thermalDEM/exchange/sphereGeometry.hpp"

#include <vector>

namespace thermalDEM {
namespace exchange {

struct REVSettings
{
    double radius;   // r_REV [m]: a few particle diameters; must exceed every particle radius
};

// Void fraction around each particle, in the order given [-].
std::vector<double> revVoidFraction(const SphereSet& particles, const REVSettings& rev,
                                    const std::vector<HalfSpace>& walls = {});

} // namespace exchange
} // namespace thermalDEM
