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

    // The face-plane test and walk of every located point (the divided mapping's 29 points
    // per particle and step), on flat tables: per cell its faces in cells() order, each as
    // face + 1 when the cell owns it and -(face + 1) when it is the neighbour; the
    // neighbour across each (-1 on the boundary). The same tests in the same order as
    // meshSearch::findCellWalk with FACE_PLANES, so the same cells are found.
    // (references to the mesh's geometry: valid while the mesh neither moves nor clears it,
    // as in this solver)
    const vectorField& Cf_;         // face centres
    const vectorField& Sf_;         // face area vectors, out of the owner
    const vectorField& C_;          // cell centres
    std::vector<int> start_;        // cell c's faces: face_[start_[c]] .. face_[start_[c+1]-1]
    std::vector<int> face_;         // signed face + 1
    std::vector<int> across_;       // the cell across that face, -1 on the boundary

    //- Whether x is on the inner side of every face plane of cell c (OpenFOAM's
    //  primitiveMesh::pointInCell: Sf . (x - Cf) > 0 out of the owner means outside)
    bool inCell(const point& x, label c) const
    {
        for (int k = start_[c]; k < start_[c + 1]; ++k)
        {
            const int s = face_[k];
            const label f = s > 0 ? s - 1 : -s - 1;
            const scalar d = Sf_[f] & (x - Cf_[f]);
            if (s > 0 ? d > 0 : -d > 0) return false;
        }
        return true;
    }

    //- The walk from seed: the seed if it holds x, else the first neighbour that holds it,
    //  else on to the neighbour whose centre is nearest x if nearer than the current
    //  cell's, else lost (-1)
    label walkFrom(const point& x, label seed) const;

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
    label walk(const point& x, label seed) const
    {
        return inCell(x, seed) ? seed : walkFrom(x, seed);
    }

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
