/*---------------------------------------------------------------------------*\
Namespace
    Foam::restartChecks

Description
    Where the particles of a run come from, decided alike on every rank (each
    check reduces its condition), before anything is read from the cloud:

      a cloud at the start time whose marker <time>/uniform/<cloudName>
          (written last, nParticles of all ranks) is missing at a time
          later than the case's first: its write did not finish
      the ranks together read fewer or more particles than the marker
          counts: a cloud missing or cut short on a rank
      no cloud at a time later than the case's first: the particles are
          never silently re-created from constant/
      a fresh start with <time>/alpha or dragSource present: restart state
          of particles that do not exist
      a restart list (U, omega, d, T, id, f, torque, Q, position) whose
          length is not the number of positions
      a restart's alpha or dragSource on some ranks but not all, or an
          alpha outside (0, 1]

    Each stops with a FatalError naming the time, the files and what to do.
    A restart from ASCII output with writePrecision below 17 is warned about:
    it continues from rounded values, not bit for bit.
\*---------------------------------------------------------------------------*/
#ifndef restartChecks_H
#define restartChecks_H

#include "fvMesh.H"
#include "volFields.H"

namespace Foam
{
namespace restartChecks
{

// Every list of a restart holds one entry per particle of the positions: a list of another
// length (a truncated or mixed-up write) is refused, naming the file and both lengths
template<class List>
inline void requireLength
(
    const List& l, const word& name, label n, const fileName& cloudDir
)
{
    if (l.size() != n)
    {
        OSstream& os = FatalErrorInFunction;
        os  << "restart from " << cloudDir << ": " << name << " holds " << l.size()
            << " entries but the positions hold " << n << " particles" << nl;
        if (n == 0)
        {
            os  << "    (no particle was read from " << (cloudDir/"positions").c_str()
                << ": is that file missing?)" << nl;
        }
        else
        {
            os  << "    (" << (cloudDir/name) << " truncated, or written by another run?)" << nl;
        }
        os  << exit(FatalError);
    }
}

//- The ranks together read nWritten particles (nLocal here; nWritten < 0: no marker)
void requireAllRead(const fvMesh& mesh, const word& cloudName, label nLocal, label nWritten);

//- No cloud anywhere at the start time: only at the case's first time
void refuseFreshStartAfterFirstTime(const fvMesh& mesh, const word& cloudName);

//- A cloud without its marker: only at the case's first time
void refuseUnfinishedWrite(const fvMesh& mesh, const word& cloudName);

//- A restart from ASCII output written with fewer than 17 digits (the controlDict's
//  writePrecision) continues from rounded values: a warning that it is not bit for bit
void warnInexactRestart(const fvMesh& mesh);

//- A fresh start: no alpha or dragSource at the start time
void refuseCouplingFields(const fvMesh& mesh);

//- A restart field (alpha, dragSource) found on some ranks only (here: on this one) stops
//  every rank, naming those without it
void requireOnEveryRank(const IOobject& io, bool here);

//- A restart's fluid fraction as read: every cell value in (0, 1]
void requireFluidFraction(const volScalarField& alpha);

} // namespace restartChecks
} // namespace Foam

#endif
