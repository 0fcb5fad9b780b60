// Particle transfer: what a particle takes with it when it leaves this system (domain
// decomposition), putting it back, finding it by gid, and the spatial order of the arrays.
#pragma once

#include "thermalDEM/dem/neighbour.hpp"
#include "thermalDEM/dem/particles.hpp"
#include "thermalDEM/dem/wallContacts.hpp"

#include <cstdint>
#include <vector>

namespace thermalDEM {

// Everything a particle takes with it when it moves to another owner (domain decomposition):
// its state, its last forces (velocity Verlet needs them), its coupling fields, and the history
// of its contacts, keyed by partner gid, including the pairs its partners hold for it.
struct ParticleRecord
{
    ParticleInit init;
    Vec3 f, torque;
    double Q = 0;
    Vec3 fExt, uFluid, fluidImpulse;
    double qExt = 0, beta = 0, hS = 0, TFluid = 0, fluidHeat = 0;
    std::vector<HistoryRecord> ownPairs;        // pairs listed on this particle
    std::vector<HistoryRecord> heldByPartners;  // pairs listed on the partner (partner gid)
    struct Wall { bool mesh; std::uint32_t wall, tri; ContactState state; };
    std::vector<Wall> walls;
};

// Particle i as it would be given to System::addParticle (state, size, material, gid).
ParticleInit initOf(const Particles& p, std::size_t i);

// The record of particle i (the lists may be empty: before the first build).
ParticleRecord recordOf(const Particles& p, std::size_t i, const NeighbourList& nl,
                        const WallContacts& walls);

// Put the forces and coupling fields of r on particle i (added from r.init already).
void restoreFields(Particles& p, std::size_t i, const ParticleRecord& r);

// Put the contact history of r back on particle i and on its partners, after a list build.
void restoreHistory(const Particles& p, std::size_t i, const ParticleRecord& r,
                    NeighbourList& nl, WallContacts& walls);

// Index of the particle with this gid, or -1.
long indexOf(const Particles& p, std::int64_t gid);

// Order of the particles along a Morton curve of cells one diameter wide, owned before ghosts,
// ties by gid: new index k holds the particle at order[k].
std::vector<std::size_t> spatialOrder(const Particles& p);

} // namespace thermalDEM
