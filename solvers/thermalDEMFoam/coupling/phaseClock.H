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
#include <cmath>
#include <cstdio>
#include <string>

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

    //- A share in percent with 3 significant digits and no exponent ("44.7", "0.0715",
    //  "100"); under 1e-4 % it is "0.0000" (a parser of the tables reads plain decimals)
    static std::string percent(double x)
    {
        char text[32];
        if (x != 0 && std::abs(x) < 1e-4) snprintf(text, sizeof text, "%.4f", 0.0);
        else if (std::abs(x) >= 1000) snprintf(text, sizeof text, "%.0f", x);
        else snprintf(text, sizeof text, "%.3g", x);
        return text;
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

    // Time inside the phases spent exchanging data between ranks (ghosts, migration, cell-map
    // sums), waiting for the other ranks included: a part of the phases, not a phase
    void addCommunication(double s) { communication_ += s; }
    double communication() const { return communication_; }

    // Of the communication, the ghost refresh of every DEM sub-step, and the part of it spent
    // waiting for the other ranks' data (a rank that computes faster waits there)
    void addRefresh(double s, double waiting) { refresh_ += s; refreshWait_ += waiting; }
    double refresh() const { return refresh_; }
    double refreshWait() const { return refreshWait_; }
    double total() const
    {
        double t = 0;
        for (double s : seconds_) t += s;
        return t;
    }

    // Adds the time from its construction to its destruction to the communication time
    struct communicationTimer
    {
        phaseClock& clock;
        std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
        explicit communicationTimer(phaseClock& c) : clock(c) {}
        ~communicationTimer()
        {
            clock.addCommunication(std::chrono::duration<double>
                (std::chrono::steady_clock::now() - t0).count());
        }
    };

    void print(Ostream& os) const
    {
        double total = 0;
        for (double s : seconds_) total += s;
        os  << nl << "thermalDEM: time per phase" << nl
            << "    phase             seconds   share" << nl;
        for (int p = 0; p < nPhases; ++p)
        {
            char line[80];
            snprintf(line, sizeof line, "    %-14s %10.3f  %6s %%", name(phase(p)), seconds_[p],
                     percent(total > 0 ? 100*seconds_[p]/total : 0.0).c_str());
            os << line << nl;
        }
        char line[80];
        snprintf(line, sizeof line, "    %-14s %10.3f", "total", total);
        os << line << nl << endl;
    }

private:

    std::array<double, nPhases> seconds_{};
    double communication_ = 0;
    double refresh_ = 0, refreshWait_ = 0;
    phase current_ = locate;
    std::chrono::steady_clock::time_point t0_;
};

} // namespace Foam

#endif
