/*---------------------------------------------------------------------------*\
Class
    Foam::injectionSource

Description
    One entry of injection {} in constant/thermalDEMProperties: where and
    when particles enter during the run, as candidates (centre, diameter)
    that particleInjection then places without overlap.

      positions   injection { batch { type positions; kind <kind>;
                      positionsFile <file>; time <t>; U (0 0 0); } }
                  the centres of constant/<file>, all at the start of the
                  first CFD step that starts at or after time
      patch       injection { feed { type patch; kind <kind>; patch <patch>;
                      rate <n per s>; U (0 0 0.1); start 0; end 1; seed 1; } }
                  rate x (the part of the CFD step inside [start, end]) per
                  step, the fraction carried over to the next; each centre
                  at random, area-weighted, on the whole patch (every rank
                  draws the same), one radius inside along the face's
                  inward normal; a centre that would overlap a DEM wall is
                  drawn again (at most maxWallDraws times, then dropped and
                  counted)

    The kind gives the material, the size distribution and the temperature
    (T overrides it). The diameters, and a patch's points, come from a
    counter-based stream of the entry's seed (particleKinds.H,
    counterUniform), so that a candidate is the same on any number of ranks
    and after a restart; the stream's position is the candidate counter,
    written with the cloud (state(), restore()).
\*---------------------------------------------------------------------------*/
#ifndef injectionSources_H
#define injectionSources_H

#include "fvMesh.H"
#include "particleKinds.H"
#include "particleLocator.H"

#include <cstdint>
#include <functional>
#include <vector>

namespace Foam
{

//- A particle waiting to be placed: where it would enter, its size, and how often placing
//  it was tried (deferred after each overlap)
struct injectionCandidate
{
    label source = -1;      // the entry of injection {} it comes from (its index)
    point x = Zero;         // centre [m]
    scalar d = 0;           // diameter [m]
    label tries = 0;        // CFD steps it was tried at
};

class injectionSource
{
public:

    enum class sourceType { positions, patch };

    //- A centre may be drawn again this many times when it overlaps a DEM wall
    static constexpr label maxWallDraws = 100;

private:

    struct triangle { point a, b, c; vector inward; };

    word name_;
    sourceType type_ = sourceType::positions;
    label kind_ = -1;
    const particleKind* kindPtr_ = nullptr;
    vector U_ = Zero;
    scalar T_ = 0;
    std::uint64_t stream_ = 0;  // the seed's stream, distinct for each entry

    // positions
    pointField points_;
    scalarField d_;
    scalar time_ = 0;
    bool done_ = false;

    // patch
    word patch_;
    std::vector<triangle> triangles_;
    std::vector<scalar> cumulativeArea_;
    scalar rate_ = 0, start_ = 0, end_ = GREAT;
    scalar carry_ = 0;          // fraction of a particle carried to the next step
    label drawn_ = 0;           // draws so far (the stream's position)
    label wallDropped_ = 0;     // candidates dropped: no draw cleared the walls

    void readPositions(const dictionary& d, const fvMesh& mesh, const particleLocator& locator,
                       const std::function<bool(const point&, scalar)>& clearOfWalls);
    void readPatch(const dictionary& d, const fvMesh& mesh, const dictionary& props);
    std::uint64_t nextDraw() { return std::uint64_t(drawn_++); }
    point drawOnPatch(std::uint64_t k, scalar r) const;

public:

    //- The entry name of injection {} (d), with the kinds of particles {}; state is the entry's
    //  state written with the cloud at a restart (empty for a fresh start); clearOfWalls tells
    //  whether a sphere (centre, radius) overlaps no DEM wall. A bad entry is a FatalIOError.
    injectionSource
    (
        const word& name,
        label index,
        const dictionary& d,
        const dictionary& props,
        const List<particleKind>& kinds,
        const fvMesh& mesh,
        const particleLocator& locator,
        const dictionary& state,
        const std::function<bool(const point&, scalar)>& clearOfWalls
    );

    const word& name() const { return name_; }
    label kind() const { return kind_; }
    const vector& U() const { return U_; }
    scalar T() const { return T_; }
    label wallDropped() const { return wallDropped_; }

    //- The candidates of the CFD step of size dt to t1 (index: this entry's), in draw order
    void candidates
    (
        label index,
        scalar t1,
        scalar dt,
        const std::function<bool(const point&, scalar)>& clearOfWalls,
        std::vector<injectionCandidate>& out
    );

    //- Its state for a restart (carried fraction, draws, done)
    dictionary state() const;

    //- What it logs at the start
    std::string describe() const;
};

//- The names of the kinds the entries of injection {} name (none without injection {})
wordList injectedKinds(const dictionary& props);

} // namespace Foam

#endif
