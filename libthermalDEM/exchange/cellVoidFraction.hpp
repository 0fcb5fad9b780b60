// Mapping of particle volume to mesh cells, and the cell void fraction it gives.
//
// The mesh is seen only through plain data: a locator callback that returns the index of the
// cell containing a point (or -1 outside the mesh), and the cell volumes. The map is a list of
// (cell, weight) pairs per particle with weights summing to 1; the solver uses the same map
// to deposit each particle's drag and heat into the cells, so what one particle takes from the
// fluid is what the cells receive.
//
//  - centre:  the whole particle goes to the cell that holds its centre (one pair).
//  - divided: the particle is split into 29 parts of equal volume, in the spirit of
//    CFDEMcoupling's "divided" model: the core sphere of radius r (1/29)^(1/3) is represented by
//    the centre; two shells, r (1/29)^(1/3)..r (15/29)^(1/3) and r (15/29)^(1/3)..r, of 14 parts
//    each, are represented by 14 points (6 along +-x, +-y, +-z, 8 along the diagonals
//    (+-1, +-1, +-1)/sqrt 3) at the shell's volume-median radius, r ((a^3 + b^3)/2)^(1/3) for a
//    shell from a to b: 0.6511 r and 0.9122 r. Each point carries 1/29 of the volume; the set's
//    centroid is the centre and its second moment 0.606 r^2 (a ball's: 0.6 r^2). Points outside
//    the mesh give their share to the points that are inside (volume is conserved while any point
//    is inside); a particle with no point inside gets no pair.
// Outside the mesh (locator -1) a centre-mapped particle gets no pair.
#pragma once

#include "thermalDEM/common/selector.hpp"
#include "thermalDEM/exchange/sphereGeometry.hpp"

#include <functional>
#include <vector>

namespace thermalDEM {
namespace exchange {

// Index of the cell containing x, or -1 if x is outside the mesh.
using CellLocator = std::function<long(const Vec3& x)>;

// Pairs of particle i: cell[k], weight[k] for k in [offset[i], offset[i+1]).
struct ParticleCellMap
{
    std::vector<std::size_t> offset;  // size n + 1
    std::vector<long> cell;
    std::vector<double> weight;       // per particle, sums to 1 (or the particle has no pair)
    // Per particle: how many of its sample points the locator found (centre: 0 or 1;
    // divided: 0..29). weight[k] * inside[i] is the number of points in cell[k]: a caller that
    // sees only part of the mesh (one rank of a decomposed case) can renormalise with the
    // count over all parts.
    std::vector<unsigned> inside;
};

ParticleCellMap centre(const SphereSet& particles, const CellLocator& locate);
ParticleCellMap divided(const SphereSet& particles, const CellLocator& locate);

// A mapping, as selected by name (keyword "voidFractionModel"): centre, divided.
using CellMapping = ParticleCellMap (*)(const SphereSet&, const CellLocator&);
const Selector<CellMapping>& cellMappings();
CellMapping selectCellMapping(const std::string& name);

// The 29 offsets of the divided scheme for a particle of radius r, the centre first [m].
std::vector<Vec3> dividedPoints(double r);

// Particle volume per cell [m3]: sum_i weight_ik 4/3 pi r_i^3.
std::vector<double> cellSolidVolume(const ParticleCellMap& map, const SphereSet& particles,
                                    std::size_t nCells);

// Cell void fraction 1 - V_solid / V_cell [-], clipped to [0, 1] (a cell smaller than the
// particles in it would otherwise go negative; use divided or larger cells then).
std::vector<double> cellVoidFraction(const ParticleCellMap& map, const SphereSet& particles,
                                     const std::vector<double>& cellVolumes);

} // namespace exchange
} // namespace thermalDEM
