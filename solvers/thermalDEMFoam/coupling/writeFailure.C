#include "writeFailure.H"

#include <cerrno>
#include <cstring>
#include <sys/statvfs.h>

void Foam::requireWritten(bool ok, const Time& runTime, const std::string& what)
{
    if (ok) return;
    const int err = errno;
    const fileName dir = runTime.path();
    struct statvfs fs;
    const bool full =
        err == ENOSPC
     || (::statvfs(dir.c_str(), &fs) == 0 && fs.f_bavail == 0);
    FatalErrorInFunction
        << "writing " << what.c_str() << " at t = " << runTime.timeName() << " failed"
        << (full ? ": no space left on the device holding " + std::string(dir) : "").c_str()
        << " (system: " << (err ? std::strerror(err) : "no reason given") << ")" << nl
        << "    Free space (or raise the quota) and restart from the last complete time"
        << " (a time without its cloud marker is refused)" << nl << exit(FatalError);
}
