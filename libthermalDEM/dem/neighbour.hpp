// Neighbour search: uniform cell grid + Verlet half list with a skin, and the contact history
// that lives beside each list entry.
//
// A pair (i, j) is listed once, on the particle with the smaller global id, so the orientation of
// a pair (and the sign of its stored tangential displacement) does not depend on storage order.
// Each list entry carries its history in flat arrays (tangential spring displacement, approach
// speed at first touch, rolling spring torque if rolling friction is on). The list is rebuilt
// when a particle has moved more than half the skin since the last build; rebuild() carries every
// pair's history over by owner and partner gid, so any reordering in between is harmless.
#pragma once

#include "thermalDEM/common/vec3.hpp"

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

// One history record of a particle, as it travels with the particle on migration.
struct HistoryRecord
{
    std::int64_t partnerGid;
    ContactState state;
};

class NeighbourList
{
public:
    // CSR: partners of particle i are j[start[i] .. start[i+1]); history beside each entry.
    std::vector<std::uint32_t> start;
    std::vector<std::uint32_t> j;
    std::vector<std::uint32_t> owner;   // owner[e] = i for e in [start[i], start[i+1])
    std::vector<Vec3> shear;
    std::vector<double> vn0;
    std::vector<Vec3> roll;         // empty unless built withRolling
    std::vector<std::uint8_t> wasTouching;  // pair overlapped at the last force evaluation

    double skin = 0;
    long builds = 0;

    // Rebuild from the particle positions, keeping the history of pairs still listed.
    void rebuild(const Particles& p, double skin, bool withRolling);

    // True when some particle (index >= from) moved more than skin/2 since the last build, or
    // the number of particles changed, or no build was made.
    bool needsRebuild(const Particles& p, std::size_t from = 0) const;

    // Positions at the last build, or nullptr if they do not match p (no build, size changed).
    const Vec3* buildPositions(const Particles& p) const;

    // Particle indices in cell order (z, y, x) from the last build, for spatial sorting.
    const std::vector<std::uint32_t>& cellOrder() const { return sorted_; }

    // Touching contacts listed on particle i (partner gid and history), e.g. for migration.
    std::vector<HistoryRecord> history(std::size_t i) const;
    // Put records back on particle i (entries with matching partner gid), after a rebuild.
    void restore(std::size_t i, const std::vector<HistoryRecord>& h, const Particles& p);

    long touching() const;

private:
    std::vector<Vec3> xBuild_;              // positions at the last build
    std::vector<std::int64_t> gidBuild_;    // gid of each index at the last build
    std::vector<std::uint32_t> cellStart_, cellOf_, sorted_;
};

} // namespace thermalDEM
