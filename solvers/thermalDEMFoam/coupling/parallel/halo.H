/*---------------------------------------------------------------------------*\
Class
    Foam::halo

Description
    The ghost layer of a decomposed run. Each rank owns the particles whose
    centres lie in its cells; owned particles within width() of a neighbour
    rank's mesh bounding box and of one of this rank's processor patches are
    copied there as ghosts (exchange(), once per CFD step), and their x, v,
    omega, T are sent again after every DEM drift (refresh(), the DEM's
    afterDrift hook), so that the force pass sees them where their owner has
    them:

      width = max(2 r_max + skin, [REV] r_REV + r_max) + 2 motion,
      motion = deltaT max(2 |v|_max + |g| deltaT, impact speed)

    (the two particles of a pair may both move toward each other over a CFD
    step). Neighbours are all ranks whose box comes near, so diagonal ranks
    of a 2 x 2 split (an edge, no face) exchange too.

    Pairs owned-ghost: the DEM lists a pair on its smaller gid whether owned
    or ghost (ghost-ghost pairs are dropped), so a pair across a processor
    boundary is computed on both ranks from identical states and history;
    each rank applies it to its owned particle only. Every pair thus acts
    once on each of its particles, with equal and opposite force and heat.

    Per-particle values between owners and their ghosts (copyToGhosts,
    sumFromGhosts) go point to point with the sizes of the last exchange.

    On one rank there are no neighbours and every step does nothing.
\*---------------------------------------------------------------------------*/
#ifndef halo_H
#define halo_H

#include "fvMesh.H"
#include "boundBox.H"

#include "thermalDEM/dem/system.hpp"

#include "phaseClock.H"

#include <cstdint>
#include <vector>

namespace Foam
{

//- bb grown by h on every side
inline boundBox expanded(const boundBox& bb, scalar h)
{
    return boundBox(bb.min() - vector::uniform(h), bb.max() + vector::uniform(h));
}

class halo
{
public:

    struct neighbourDomain
    {
        label proc = -1;                        // neighbour rank
        boundBox box;                           // its mesh's bounding box
        std::vector<std::size_t> send;          // owned indices sent to it as ghosts
        std::vector<std::int64_t> ghostGid;     // gids of its ghosts here, in received order
        std::vector<std::size_t> ghost;         // their particle indices
    };

private:

    const fvMesh& mesh_;
    thermalDEM::System& sys_;
    const vector g_;
    const scalar revRadius_;            // REV radius [m], 0 without REV
    phaseClock& clock_;
    const bool decomposed_;

    std::vector<neighbourDomain> domains_;
    List<boundBox> rankBoxes_;          // every rank's mesh bounding box (O(ranks) data)
    DynamicList<boundBox> patchBoxes_;  // this rank's processor patches
    scalar rMax_ = 0;                   // largest particle radius, all ranks [m]
    scalar reach_ = 0;                  // ranks within this of our box are neighbours [m]
    scalar motion_ = 0;                 // motion budget over one CFD step [m]
    scalar width_ = 0;                  // ghost layer width [m]
    std::vector<thermalDEM::Vec3> xExchanged_;  // owned centres at the last exchange
    std::vector<std::vector<thermalDEM::System::GhostState>> refreshSend_, refreshRecv_;

    void addNeighbours();
    void updateWidth(scalar dt);

public:

    halo
    (
        const fvMesh& mesh,
        thermalDEM::System& sys,
        const vector& g,
        scalar revRadius,
        phaseClock& clock
    );

    //- Find the neighbour ranks (after the particles were added); rMax: the largest radius
    //  a particle may have (of the kinds, injected ones too) [m]
    void setUp(scalar rMax);

    //- Send the owned particles near each neighbour as ghosts, replace the ghosts here
    void exchange();

    //- The ghosts' x, v, omega, T from their owners (after every DEM drift), and with them
    //  whether the owners' particles moved far enough for a list rebuild at this sub-step:
    //  returns whether one's did (rebuildHere: whether this rank's did)
    bool refresh(bool rebuildHere);

    //- At a restart: pairs listed on a ghost get their history from its owner
    void syncRestartHistory();

    //- Per-particle values (width doubles per particle, indexed like the DEM's arrays):
    //  copied from each owner to its ghosts, or summed from the ghosts into their owner
    void copyToGhosts(std::vector<double>& v, int width) const;
    void sumFromGhosts(std::vector<double>& v, int width) const;

    // For the migration
    const std::vector<neighbourDomain>& domains() const { return domains_; }
    scalar motionBudget() const { return motion_; }
    scalar width() const { return width_; }
    const std::vector<thermalDEM::Vec3>& exchangedCentres() const { return xExchanged_; }
};

} // namespace Foam

#endif
