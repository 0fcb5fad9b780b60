/*---------------------------------------------------------------------------*\
Class
    Foam::runStop

Description
    A request to stop the run, made by a part of the cloud that found the
    coupling cannot go on (particles outside the mesh, fluid fraction below
    alphaMin, a CFD step that is not a whole number of DEM steps, particles
    lost in a migration). The cloud returns at once; the solver, which owns
    Time, writes the state reached and then stops with the message and what
    it wrote (stopRun.H). Every rank requests together (the conditions are
    reduced), so every rank writes and stops together.
\*---------------------------------------------------------------------------*/
#ifndef runStop_H
#define runStop_H

#include "dictionary.H"

#include <functional>
#include <string>

namespace Foam
{

class runStop
{
    bool requested_ = false;
    std::string where_;             // the function that asked
    std::function<void(Ostream&)> message_;     // writes why; what was written follows
    const dictionary* dict_ = nullptr;      // the input to blame, if any

public:

    //- Ask to stop; message writes why (into the error's own stream, so numbers print as
    //  any error's do); dict: the input the message is about (an IO error), or null
    void request(const std::string& where, std::function<void(Ostream&)> message,
                 const dictionary* dict = nullptr);

    bool requested() const { return requested_; }

    //- Stop the run with the message followed by written (what the solver wrote)
    [[noreturn]] void stop(const std::string& written) const;
};

} // namespace Foam

#endif
