/*---------------------------------------------------------------------------*\
Function
    Foam::addDEMWalls

Description
    The DEM's walls from the mesh's patches and the walls {} sub-dictionary
    of thermalDEMProperties. Every wall patch becomes a DEM wall (its faces,
    fan-triangulated) and must match an entry (regular expressions allowed);
    another patch (an inlet acting as distributor plate) becomes one only
    when named literally. plane yes: the patch's flat sides become infinite
    planes, far cheaper than its triangles.

    In a decomposed run every rank has the whole patch, in the undecomposed
    face order (decomposePar's faceProcAddressing), so that triangle indices,
    the keys of wall contact history, are those of the serial run.
\*---------------------------------------------------------------------------*/
#ifndef demWalls_H
#define demWalls_H

#include "fvMesh.H"

#include "thermalDEM/dem/system.hpp"

namespace Foam
{

//- Add the walls of dict's walls {} to sys (its materials are known)
void addDEMWalls(const fvMesh& mesh, const dictionary& dict, thermalDEM::System& sys);

} // namespace Foam

#endif
