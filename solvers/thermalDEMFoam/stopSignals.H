/*---------------------------------------------------------------------------*\
Class
    Foam::stopSignals

Description
    SIGTERM (a batch system's time limit, kill) and SIGINT (Ctrl-C) stop the
    run with its state written, as OpenFOAM's stopAt writeNow does: the
    handler only records the signal; poll(), called by every rank before each
    time step, reduces it over the ranks (a signal may reach them at different
    steps) and sets Time::stopAt(saWriteNow), so that the step that follows
    is computed, written (fields and cloud) and is the last. A second signal
    while stopping ends the run at once (the default action).
\*---------------------------------------------------------------------------*/
#ifndef stopSignals_H
#define stopSignals_H

#include "Time.H"

namespace Foam
{

class stopSignals
{
    Time& runTime_;
    bool stopping_ = false;

public:

    //- Install the handlers for SIGTERM and SIGINT
    explicit stopSignals(Time& runTime);

    //- Restore the previous handlers
    ~stopSignals();

    //- Before each time step, on every rank: a signal received by any rank stops the run
    //  after the next step, written
    void poll();
};

} // namespace Foam

#endif
