// Neighbour search: uniform cell grid + Verlet half list with a skin, and the contact history
// that lives beside each list entry.
//
// A pair (i, j) is listed once, on the particle with the smaller global id, so the orientation of
// a pair (and the sign of its stored tangential displacement) does not depend on storage order.
// Each list entry carries its history (partner gid, tangential spring displacement, rolling
// torque, approach speed at first touch). The list is rebuilt when a particle has moved more than
// half the skin since the last build; rebuild() carries every pair's history over by partner gid.
#pragma once

#include "dem/vec3.hpp"

#include <cstdint>
#include <vector>

namespace thermalDEM {

struct Particles;

// History of one contact (particle-particle, particle-plane or particle-triangle).
struct ContactState
{
    Vec3 shear;             // Mindlin tangential spring displacement [m]
    Vec3 roll;              // EPSD rolling spring torque [N m]
    double vn0 = 0;         // normal approach speed at first touch [m/s] (0: not touching)
};

class NeighbourList
{
public:
    // CSR: partners of particle i are j[start[i] .. start[i+1]).
    std::vector<std::uint32_t> start;
    std::vector<std::uint32_t> j;
    std::vector<std::int64_t> partnerGid;
    std::vector<ContactState> state;

    double skin = 0;
    long builds = 0;

    // Rebuild from the particle positions, keeping the history of pairs that are still listed
    // (found by owner and partner gid, so any reordering of the particles in between is fine).
    void rebuild(const Particles& p, double skin);

    // True when some particle moved more than skin/2 since the last build (or none was made).
    bool needsRebuild(const Particles& p) const;

    // History entries of particle i (for migration): partner gids and states.
    std::size_t count(std::size_t i) const { return start[i + 1] - start[i]; }

    // Particle indices in cell order (z, y, x), for spatial sorting; rebuilds the list.
    std::vector<std::uint32_t> cellOrder(const Particles& p, double skin);

private:
    std::vector<Vec3> xBuild_;      // positions at the last build
    std::vector<std::int64_t> ownerGid_;    // gid of each list owner at the last build
    // scratch for the grid
    std::vector<std::uint32_t> cellStart_, cellOf_, sorted_;
};

} // namespace thermalDEM
