/*---------------------------------------------------------------------------*\
Function
    Foam::addParticles

Description
    The particles the run starts with, added to the DEM system, from the
    first of:

      the cloud written at the start time (a restart: <time>/lagrangian/
          <cloudName>, with its restart state when written by this solver)
      particles { fill { min; max; number; seed; } }: random sequential
          addition without overlap, deterministic for a seed
      particles { positionsFile <file>; }: constant/<file>, a vectorField
          (DPMFoam's format)

    A later start time without a cloud, a cloud missing or cut short on a
    rank, and a fresh start with coupling fields present stop the run
    (restartChecks.H): the particles are never silently re-created.

    In a decomposed run each rank keeps the particles its own cells hold:
    a restart reads its processor directory, a positions file is streamed
    (no rank holds all of it), and a fill tests its candidates in chunks on
    every rank, drawing the serial sequence.
\*---------------------------------------------------------------------------*/
#ifndef particleSources_H
#define particleSources_H

#include "cloudIO.H"
#include "particleKinds.H"
#include "particleLocator.H"

namespace Foam
{

//- Add the particles of the kinds of particles {} (or of the restart) to sys; returns the
//  restart state to apply after the system is initialised (null without a restart). A kind
//  of injectedKinds may have neither fill nor positionsFile (it enters during the run only).
autoPtr<cloudIO::restartState> addParticles
(
    const fvMesh& mesh,
    const List<particleKind>& kinds,
    const wordList& injectedKinds,
    const word& cloudName,
    const particleLocator& locator,
    thermalDEM::System& sys
);

} // namespace Foam

#endif
