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
    starts from them) and the contact histories (contactKind, contactOther,
    contactTri, contactShear, contactRoll, contactVn0: one list per particle,
    one entry per touching contact recorded on it, so that decomposePar and
    reconstructPar carry them; written with 17 digits). Last, on every rank,
    <time>/uniform/<cloudName> (nParticles: the particles of all ranks; the
    kinds' names; the injection's state): a restart checks that the ranks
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

//- Write the owned particles that have a cell (cell[i] >= 0), at the current time; the
//  marker keeps the kinds' names and the injection's state (particleInjection.H)
void writeParticles
(
    const fvMesh& mesh,
    const word& cloudName,
    const wordList& kindNames,
    const dictionary& injection,
    const thermalDEM::System& sys,
    const std::vector<long>& cell
);

//- The number of particles of all ranks written at the start time (<time>/uniform/
//  <cloudName>), -1 when no rank has that record
label writtenParticles(const fvMesh& mesh, const word& cloudName);

//- The names of the particle kinds the cloud at the start time was written with (the same
//  record), empty when it was written before kinds were kept
wordList writtenKinds(const fvMesh& mesh, const word& cloudName);

//- The impact speed [m/s] at which the run that wrote the cloud at the start time assessed
//  this rank's DEM step limit (the same record, this rank's), -1 when it was not kept
scalar writtenImpactSpeed(const fvMesh& mesh, const word& cloudName);

//- The injection's state the cloud at the start time was written with (the same record;
//  the master's, on every rank), empty when there is none
dictionary writtenInjection(const fvMesh& mesh, const word& cloudName);

//- The restart state of the cloud registry c (read from its time), in cloudDir, for the
//  particles of these ids (read already, one per position)
autoPtr<restartState> readRestartState(const objectRegistry& c, const fileName& cloudDir,
                                       const word& cloudName, const labelUList& ids);

//- Put the restart state into the initialised system (its owned particles in the order read)
void restore(const restartState& state, thermalDEM::System& sys);

//- The contact-history fields of the particles kept (indices into the owned particles)
void writeContactFields(const objectRegistry& c, const thermalDEM::System& sys,
                        const std::vector<std::size_t>& kept);

//- The contact records read from the contact-history fields in cloudDir, for the particles
//  of these ids
std::vector<thermalDEM::System::ContactRecord> readContactFields(const objectRegistry& c,
                                                                const fileName& cloudDir,
                                                                const labelUList& ids);

//- The contact records of the one-file format written before the contact fields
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
