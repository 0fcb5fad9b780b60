/*---------------------------------------------------------------------------*\
Class
    Foam::migration

Description
    After the DEM sub-steps of a decomposed run, an owned particle whose
    centre left the rank's cells is sent with its full state (particleRecord
    migrant: velocities, spin, temperature, last forces and heat rate, the
    coupling values, the histories of its contacts with particles and walls)
    to the neighbours whose mesh box holds it; the one that finds it in its
    cells inserts it. The sender keeps it as a ghost until the ghost exchange
    that follows, so that its pairs with the sender's particles keep their
    history (the neighbour list carries history by gid over rebuilds).

    The particle count over the ranks is conserved; a loss requests a stop.
    On one rank nothing leaves and run() does nothing.
\*---------------------------------------------------------------------------*/
#ifndef migration_H
#define migration_H

#include "halo.H"
#include "particleCouplingValues.H"
#include "particleLocator.H"
#include "runStop.H"

namespace Foam
{

class migration
{
    const fvMesh& mesh_;
    thermalDEM::System& sys_;
    halo& halo_;
    const particleLocator& locator_;
    phaseClock& clock_;
    const bool decomposed_;
    label nGlobal_ = 0;                 // particles over all ranks (conserved but for removed())
    label motionWarnings_ = 0;
    label nMigrated_ = 0;               // particles that changed rank, cumulative

    //- Where the owned particles are now: the indices of those outside this rank's cells
    std::vector<std::size_t> relocate(particleCouplingValues& values);

public:

    migration
    (
        const fvMesh& mesh,
        thermalDEM::System& sys,
        halo& h,
        const particleLocator& locator,
        phaseClock& clock
    );

    //- Count the particles over the ranks (after they were added)
    void setUp();

    //- Move the particles that left to the ranks that hold them (a stop is requested
    //  when the count over the ranks changed)
    void run(particleCouplingValues& values, runStop& stop);

    //- n particles were taken out on purpose (escapePatches) since the last run, over all
    //  ranks: the count it checks after each migration is lowered by as many
    void removed(label n) { nGlobal_ -= n; }

    //- n particles were put in on purpose (injection) since the last run, over all ranks
    void added(label n) { nGlobal_ += n; }
};

} // namespace Foam

#endif
