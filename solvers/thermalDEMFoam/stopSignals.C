#include "stopSignals.H"

#include <csignal>
#include <unistd.h>

namespace
{

volatile std::sig_atomic_t received = 0;    // the signal number, 0: none
struct sigaction oldTerm, oldInt;

extern "C" void onStopSignal(int sig)
{
    if (received)
    {
        // a second signal: the default action, now
        std::signal(sig, SIG_DFL);
        std::raise(sig);
        return;
    }
    received = sig;
    const char msg[] = "\nthermalDEMFoam: stop signal received: writing the next step and stopping\n";
    const ssize_t n = ::write(STDERR_FILENO, msg, sizeof(msg) - 1);
    (void)n;
}

} // namespace


Foam::stopSignals::stopSignals(Time& runTime)
:
    runTime_(runTime)
{
    struct sigaction sa;
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    sigaction(SIGTERM, &sa, &oldTerm);
    sigaction(SIGINT, &sa, &oldInt);
}


Foam::stopSignals::~stopSignals()
{
    sigaction(SIGTERM, &oldTerm, nullptr);
    sigaction(SIGINT, &oldInt, nullptr);
}


void Foam::stopSignals::poll()
{
    if (stopping_) return;
    label sig = received;
    reduce(sig, maxOp<label>());
    if (sig)
    {
        stopping_ = true;
        Info<< "thermalDEM: signal " << sig << " (" << (sig == SIGTERM ? "SIGTERM" : "SIGINT")
            << ") received: the next step is written and the run stops (stopAt writeNow)"
            << nl << endl;
        runTime_.stopAt(Time::saWriteNow);
    }
}
