// Particle-wall contacts: the candidate lists (walls within radius + skin at the last list
// build, with each contact's history beside it) and the force pass over them. Planes and
// triangulated meshes share the Hertz-Mindlin kernel; a mesh contact seen through several
// triangles (shared edge or vertex) counts once.
#pragma once

#include "thermalDEM/dem/contactPass.hpp"
#include "thermalDEM/dem/energyLedger.hpp"
#include "thermalDEM/dem/neighbour.hpp"
#include "thermalDEM/dem/pairTable.hpp"
#include "thermalDEM/dem/particles.hpp"
#include "thermalDEM/dem/releaseCheck.hpp"
#include "thermalDEM/dem/walls.hpp"

#include <cstdint>
#include <vector>

namespace thermalDEM {

// Wall contact candidates, CSR over the owned particles; wall = plane or mesh index, tri =
// triangle index (0 for planes); history beside each entry.
struct WallList
{
    std::vector<std::uint32_t> start, wall, tri;
    std::vector<ContactState> state;
    std::vector<std::int64_t> ownerGid;     // gid of each owner index at the build
    std::vector<std::uint32_t> owner;       // owner index of each entry (plane list only)

    bool built(std::size_t i) const { return i + 1 < start.size(); }
};

class WallContacts
{
public:
    // Rebuild both lists from the positions, carrying history over by (owner gid, wall, tri).
    void rebuild(const Particles& p, const std::vector<PlaneWall>& planes,
                 const std::vector<TriangleWall>& meshes, double skin);

    // Add the wall forces, torques and heat rates of the owned particles to p.
    void compute(Particles& p, const std::vector<PlaneWall>& planes,
                 const std::vector<TriangleWall>& meshes, const PairTable& table,
                 const ContactPass& pass, ReleaseCheck& release, EnergyLedger& ledger);

    // Add the elastic energy stored in the plane contacts to elastic [J].
    void addElasticEnergy(double& elastic, const Particles& p,
                          const std::vector<PlaneWall>& planes, const PairTable& table) const;

    WallList& planes() { return planeList_; }
    WallList& triangles() { return triList_; }
    const WallList& planes() const { return planeList_; }
    const WallList& triangles() const { return triList_; }

private:
    WallList planeList_, triList_;
    // scratch of planeForces: each entry's distance, the entries to act on
    std::vector<double> planeDist_;
    std::vector<std::uint8_t> planeAct_;
    std::vector<std::uint32_t> planeActive_;

    void planeForces(Particles& p, const std::vector<PlaneWall>& planes, const PairTable& table,
                     const ContactPass& pass, ReleaseCheck& release, EnergyLedger& ledger);
    void triangleForces(Particles& p, const std::vector<TriangleWall>& meshes,
                        const PairTable& table, const ContactPass& pass, ReleaseCheck& release,
                        EnergyLedger& ledger);
};

} // namespace thermalDEM
