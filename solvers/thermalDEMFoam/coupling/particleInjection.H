/*---------------------------------------------------------------------------*\
Class
    Foam::particleInjection

Description
    Particles that enter during the run (thermalDEMProperties injection {},
    injectionSources.H). At the start of each CFD step the candidates of the
    step (those deferred before, oldest first, then the entries' new ones in
    the order of injection {}) are placed:

      - a candidate whose centre no rank's cells hold is dropped (counted);
      - one whose sphere overlaps a particle (owned or ghost) or a candidate
        placed before it in the same step is deferred to the next step and
        tried again; after maxTries steps it is dropped (counted, logged);
      - else it enters with the next id (ids continue after the largest ever
        given), the entry's velocity and temperature, and the kind's
        material; the rank whose cell holds the centre adds it.

    Every rank draws every candidate in the same order, and the overlap
    with particles is the answer of the rank holding the centre (its ghost
    layer, at least 2 r_max + skin wide, holds every particle that can
    touch it), so that 1 and N ranks add the same particles.

    What they bring in (count, mass, heat m c T) is summed for bed.dat's
    balance; each particle that enters is a line of
    postProcessing/injection/<startTime>/injected.dat (time id kind d x y z
    T). The state (ids, the entries' carried fraction and stream position,
    the deferred candidates) is written with the cloud (state()) and read
    back at a restart, which then continues bit for bit.
\*---------------------------------------------------------------------------*/
#ifndef particleInjection_H
#define particleInjection_H

#include "injectionSources.H"
#include "particleCouplingValues.H"
#include "particleFlux.H"

#include "thermalDEM/dem/system.hpp"

#include <fstream>
#include <memory>
#include <vector>

namespace Foam
{

class particleInjection
{
public:

    //- What the particles that entered brought in, over all ranks
    struct broughtIn : particleFlux     // as they entered
    {
        label deferred = 0;         // candidates waiting (after this step)
        label dropped = 0;          // candidates given up (overlap, outside, walls)
    };

    //- A deferred candidate is tried at this many CFD steps before it is dropped
    static constexpr label maxTries = 10;

private:

    const fvMesh& mesh_;
    thermalDEM::System& sys_;
    const List<particleKind>& kinds_;
    const particleLocator& locator_;
    std::vector<injectionSource> sources_;
    std::vector<injectionCandidate> deferred_;
    label nextId_ = 0;
    scalar dMax_ = 0;                   // largest diameter of all kinds [m]
    broughtIn total_;                   // since the start of this run
    label droppedBefore_ = 0;           // dropped in the run(s) before a restart
    std::unique_ptr<std::ofstream> file_;   // injected.dat, on the master

    bool clearOfWalls(const point& x, scalar r) const;
    void writeLines(const std::vector<injectionCandidate>& entered, label firstId);

public:

    //- The entries of injection {} of props (none: any() is false); state: the injection
    //  record written with the cloud at the start time (empty for a fresh start). Needs the
    //  DEM walls and the kinds; a bad entry is a FatalIOError.
    particleInjection
    (
        const fvMesh& mesh,
        const dictionary& props,
        const List<particleKind>& kinds,
        thermalDEM::System& sys,
        const particleLocator& locator,
        const dictionary& state
    );

    bool any() const { return !sources_.empty(); }

    //- The largest speed an injected particle of kind k may hit something at [m/s]: the
    //  fastest entry of that kind plus the free fall over the mesh's height along g (they
    //  may enter anywhere); 0 when no entry injects kind k
    scalar impactSpeed(label k, const vector& g) const;

    //- After the particles of the start are added: ids go on after theirs (collective)
    void setUp();

    //- Place the candidates of the CFD step of size dt ending at t1 (collective); returns
    //  this step's, over all ranks
    broughtIn run(particleCouplingValues& values, scalar t1, scalar dt);

    //- Since the start of the run, over all ranks
    const broughtIn& total() const { return total_; }

    //- The state to write with the cloud
    dictionary state() const;
};

} // namespace Foam

#endif
