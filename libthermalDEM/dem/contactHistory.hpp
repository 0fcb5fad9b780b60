// Contact history export and import: the state a restart needs beyond positions and
// velocities. Pairs are keyed by gid, so the records survive any reordering of the particle
// arrays and any rebuild of the lists.
#pragma once

#include "thermalDEM/dem/neighbour.hpp"
#include "thermalDEM/dem/particles.hpp"
#include "thermalDEM/dem/wallContacts.hpp"

#include <cstdint>
#include <vector>

namespace thermalDEM {

// History of one touching contact of an owned particle.
struct ContactRecord
{
    enum Kind : int { pair = 0, plane = 1, triangle = 2 };
    std::int64_t gid;       // the particle
    int kind;
    std::int64_t other;     // partner gid (pair), plane index or mesh index
    int tri;                // triangle index (triangle), else 0
    ContactState state;
};

// Every touching contact of the owned particles.
std::vector<ContactRecord> exportHistory(const Particles& p, const NeighbourList& nl,
                                         const WallContacts& walls);

// Put records back (lists built); records of contacts not in the lists are ignored. Returns
// the wall records applied plus the pair records handed to the neighbour list.
std::size_t importHistory(const std::vector<ContactRecord>& records, const Particles& p,
                          NeighbourList& nl, WallContacts& walls);

} // namespace thermalDEM
