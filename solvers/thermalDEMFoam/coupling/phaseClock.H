/*---------------------------------------------------------------------------*\
Class
    Foam::phaseClock

Description
    Wall-clock time spent in each named phase of the coupling loop, printed as
    a table at the end of the run (as CFDEMcoupling's named clocks do).

Usage
        phaseClock clock({"locate", "DEM", ...});
        clock.start(phaseClock::DEM); ... clock.stop();
\*---------------------------------------------------------------------------*/
#ifndef phaseClock_H
#define phaseClock_H

#include "Ostream.H"

#include <array>
#include <chrono>

namespace Foam
{

class phaseClock
{
public:

    enum phase { locate, voidFraction, interpolate, exchange, DEM, deposit, fluid, output, nPhases };

    static const char* name(phase p)
    {
        static const char* names[nPhases] =
        {
            "locate", "voidFraction", "interpolate", "exchange", "DEM", "deposit",
            "fluid solve", "output"
        };
        return names[p];
    }

    void start(phase p)
    {
        current_ = p;
        t0_ = std::chrono::steady_clock::now();
    }

    void stop()
    {
        seconds_[current_] +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    }

    double seconds(phase p) const { return seconds_[p]; }

    void print(Ostream& os) const
    {
        double total = 0;
        for (double s : seconds_) total += s;
        os  << nl << "thermalDEM: time per phase" << nl
            << "    phase             seconds   share" << nl;
        for (int p = 0; p < nPhases; ++p)
        {
            char line[80];
            snprintf(line, sizeof line, "    %-14s %10.3f  %5.1f %%", name(phase(p)),
                     seconds_[p], total > 0 ? 100*seconds_[p]/total : 0.0);
            os << line << nl;
        }
        char line[80];
        snprintf(line, sizeof line, "    %-14s %10.3f", "total", total);
        os << line << nl << endl;
    }

private:

    std::array<double, nPhases> seconds_{};
    phase current_ = locate;
    std::chrono::steady_clock::time_point t0_;
};

} // namespace Foam

#endif
