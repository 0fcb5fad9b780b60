/*---------------------------------------------------------------------------*\
Class
    Foam::particleLocator

Description
    Finds the cell of this rank holding a point: a walk from a known cell
    when there is one, else OpenFOAM's octree. Used for the particles'
    centres every step, the divided mapping's points, and to decide which
    particles a rank keeps.
\*---------------------------------------------------------------------------*/
#ifndef particleLocator_H
#define particleLocator_H

#include "fvMesh.H"
#include "meshSearch.H"

#include "thermalDEM/dem/particles.hpp"

#include <string>
#include <vector>

namespace Foam
{

class particleLocator
{
    meshSearch search_;
    boundBox localBox_;             // this rank's mesh points, a little inflated

public:

    explicit particleLocator(const fvMesh& mesh);

    //- The cell holding x by the tree search, or -1: only points inside the rank's box are
    //  searched (OpenFOAM's octree, asked about a point outside its box, tests every cell of
    //  the nearest leaf: most ghost points of a decomposed run are such points)
    label treeFindCell(const point& x) const
    {
        return localBox_.contains(x) ? search_.findCell(x, -1) : -1;
    }

    //- The cell holding x by a walk from seed (-1 when the walk is lost)
    label walk(const point& x, label seed) const { return search_.findCell(x, seed); }

    //- The cell holding x: a walk from its last cell (if any), else the tree
    label relocate(const point& x, label last) const
    {
        const label c = last >= 0 ? walk(x, last) : -1;
        return c < 0 ? treeFindCell(x) : c;
    }

    //- Particles outside this rank's cells, after locate()
    struct outside
    {
        label n = 0;
        std::string firstIds;       // the first five gids, each after a space
    };

    //- The cells of the owned particles, walked from the cells they had (-1: none)
    outside locate(const thermalDEM::Particles& P, std::vector<long>& cell) const;
};

} // namespace Foam

#endif
