/*---------------------------------------------------------------------------*\
Function
    Foam::wholePatch

Description
    The whole of a wall patch on every rank of a decomposed run: walls are
    surface data, not particle data, and a particle near a processor boundary
    may touch a face its neighbour holds. In the undecomposed patch's face
    order when decomposePar's faceProcAddressing is there, else in rank order.
    On one rank the patch is whole already: nothing to do.
\*---------------------------------------------------------------------------*/
#ifndef wholePatch_H
#define wholePatch_H

#include "fvMesh.H"

namespace Foam
{

//- pts and faces (this rank's part of pp on entry) become the whole patch
void wholePatch(const fvMesh& mesh, const polyPatch& pp, pointField& pts, faceList& faces);

} // namespace Foam

#endif
