/*---------------------------------------------------------------------------*\
Function
    Foam::requireWritten

Description
    A write that failed (a full disk, a quota, a directory gone) stops the run
    with a FatalError that says so: the file or time, the system's reason
    (errno), and "no space left" when the device holding the case has no
    space (errno ENOSPC or no free block); OpenFOAM's own IOstream error at
    the first failed output is caught for it (writeOrStop). The cloud's marker is written
    after every other file of the cloud, so a time whose write failed is
    refused by a restart (restartChecks).
\*---------------------------------------------------------------------------*/
#ifndef writeFailure_H
#define writeFailure_H

#include "Time.H"
#include "error.H"

#include <string>

namespace Foam
{

//- ok false: stop, naming what (a file or "the fields") at the current time
void requireWritten(bool ok, const Time& runTime, const std::string& what);

//- Run write() (true: written); OpenFOAM's own stop at the first failed output (an IOstream
//  error naming only the operation) is caught and reported by requireWritten
template<class Write>
void writeOrStop(const Time& runTime, const std::string& what, Write&& write)
{
    const bool throwing = FatalIOError.throwExceptions();
    bool ok = false;
    std::string file = what;
    try
    {
        ok = write();
    }
    catch (const IOerror& err)
    {
        file = err.ioFileName();
    }
    FatalIOError.throwExceptions(throwing);
    requireWritten(ok, runTime, file);
}

} // namespace Foam

#endif
