/*---------------------------------------------------------------------------*\
Namespace
    Foam::cloudIO

Description
    The particles on disk, in OpenFOAM's own lagrangian format so that
    ParaView's reader, foamToVTK, decomposePar and reconstructPar need
    nothing extra: <time>/lagrangian/<cloudName>/positions (and coordinates)
    through a passiveParticleCloud, one IOField per property (U, omega, d, T,
    id), and the restart state beyond them: exact centres (position), the
    last step's force, torque and heat rate (f, torque, Q: velocity Verlet
    starts from them) and the contact histories (contactHistory, one
    touching contact a line). Last, on every rank, <time>/uniform/<cloudName>
    (nParticles: the particles of all ranks): a restart checks that the ranks
    read that many, so that a cloud missing on one rank is not taken for an
    empty rank, and a time whose write did not finish has no marker.
\*---------------------------------------------------------------------------*/
#ifndef cloudIO_H
#define cloudIO_H

#include "fvMesh.H"
#include "vectorField.H"
#include "autoPtr.H"
#include "restartChecks.H"

#include "thermalDEM/dem/system.hpp"

#include <vector>

namespace Foam
{
namespace cloudIO
{

//- What a restart reads beyond the particles' initial state, applied after the system is
//  initialised
struct restartState
{
    vectorField f, torque;
    scalarField Q;
    std::vector<thermalDEM::System::ContactRecord> history;
};

//- Write the owned particles that have a cell (cell[i] >= 0), at the current time
void writeParticles
(
    const fvMesh& mesh,
    const word& cloudName,
    const thermalDEM::System& sys,
    const std::vector<long>& cell
);

//- The number of particles of all ranks written at the start time (<time>/uniform/
//  <cloudName>), -1 when no rank has that record
label writtenParticles(const fvMesh& mesh, const word& cloudName);

//- The restart state of the cloud registry c (read from its time), in cloudDir; the
//  contact history of a decomposed serial state is read from the undecomposed case
autoPtr<restartState> readRestartState(const objectRegistry& c, const fileName& cloudDir,
                                       const word& cloudName);

//- Put the restart state into the initialised system (its owned particles in the order read)
void restore(const restartState& state, thermalDEM::System& sys);

//- False if the write failed (a full disk)
bool writeContactHistory(const fileName& file, const thermalDEM::System& sys);
std::vector<thermalDEM::System::ContactRecord> readContactHistory(const fileName& file);

//- At a restart: the field written at the start time, if there is one (the fluid fraction
//  the last step used, the drag impulses it deposited)
//  (on every rank or none: restartChecks::requireOnEveryRank); true if read
template<class FieldType>
bool readIfPresent(FieldType& field)
{
    const fvMesh& mesh = field.mesh();
    IOobject io
    (
        field.name(), mesh.time().timeName(), mesh, IOobject::MUST_READ,
        IOobject::NO_WRITE, false
    );
    const bool here = io.typeHeaderOk<FieldType>(true);
    restartChecks::requireOnEveryRank(io, here);
    if (here)
    {
        field == FieldType(io, mesh);
        Info<< "thermalDEM: restart reads " << field.name() << nl;
    }
    return here;
}

} // namespace cloudIO
} // namespace Foam

#endif
