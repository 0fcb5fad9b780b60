/*---------------------------------------------------------------------------*\
Class
    Foam::runProgress

Description
    The solver's progress line, one per coupling step:

      thermalDEM: t = 0.412 of 30 s (1.4 %), step 52.3 ms wall, about 25 min left,
          energy residual (in - stored)/max(in, stored) 5.6e-12

    (one line; the residual is bed.dat's relResidual, only with an energy
    equation)

    The time left is the simulated time left times the wall time per simulated
    second over the last steps (a moving window of nWindow steps: start-up
    and a changing bed make the whole run's average mislead), rounded to what a
    reader needs: "under 5 s", 5 s under a minute, 10 s under ten minutes, then minutes,
    then 5 minutes over an hour.
\*---------------------------------------------------------------------------*/
#ifndef runProgress_H
#define runProgress_H

#include "Time.H"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <string>

namespace Foam
{

class runProgress
{
    static constexpr std::size_t nWindow = 20;

    using clock = std::chrono::steady_clock;

    const Time& runTime_;
    clock::time_point last_ = clock::now();     // OpenFOAM's clockTime counts whole seconds
    std::deque<std::pair<scalar, scalar>> window_;  // (wall s, simulated s) per step
    scalar wall_ = 0, simulated_ = 0;               // sums over the window

public:

    explicit runProgress(const Time& runTime)
    :
        runTime_(runTime)
    {}

    //- A duration [s] rounded as the class description says, as "about 3 min 20 s"
    static std::string rounded(scalar s)
    {
        auto step = [](scalar x, scalar by) { return by*std::round(x/by); };
        char text[64];
        if (s < 2.5) return "under 5 s";
        if (s < 60)
        {
            snprintf(text, sizeof text, "%.0f s", step(s, 5));
        }
        else if (s < 600)
        {
            const long r = long(step(s, 10));
            snprintf(text, sizeof text, "%ld min %02ld s", r/60, r % 60);
        }
        else if (s < 3600)
        {
            snprintf(text, sizeof text, "%.0f min", step(s, 60)/60);
        }
        else
        {
            const long r = long(step(s, 300))/60;
            snprintf(text, sizeof text, "%ld h %02ld min", r/60, r % 60);
        }
        return std::string("about ") + text;
    }

    //- The line of the step just done; the residual part only with an energy equation
    void print(Ostream& os, bool energy, scalar relativeResidual)
    {
        const clock::time_point now = clock::now();
        const scalar stepWall = std::chrono::duration<double>(now - last_).count();
        last_ = now;
        window_.emplace_back(stepWall, runTime_.deltaTValue());
        wall_ += stepWall;
        simulated_ += runTime_.deltaTValue();
        if (window_.size() > nWindow)
        {
            wall_ -= window_.front().first;
            simulated_ -= window_.front().second;
            window_.pop_front();
        }

        const scalar t = runTime_.value(), end = runTime_.endTime().value();
        const scalar left = max(end - t, scalar(0));
        char line[256];
        const scalar ms = 1e3*stepWall;
        snprintf(line, sizeof line, ms < 1000
                 ? "thermalDEM: t = %.6g of %.6g s (%.1f %%), step %.3g ms wall, "
                 : "thermalDEM: t = %.6g of %.6g s (%.1f %%), step %.0f ms wall, ",
                 t, end, end > 0 ? 100*t/end : 100.0, ms);
        os  << line;
        if (left < 0.5*runTime_.deltaTValue()) os << "done";  // Time::run()'s end test
        else if (wall_ <= 0 || simulated_ <= 0) os << "time left unknown";
        else os << rounded(left*wall_/simulated_).c_str() << " left";
        if (energy)
        {
            snprintf(line, sizeof line, ", energy residual (in - stored)/max(in, stored) %.2g",
                     relativeResidual);
            os  << line;
        }
        os  << nl << endl;
    }
};

} // namespace Foam

#endif
