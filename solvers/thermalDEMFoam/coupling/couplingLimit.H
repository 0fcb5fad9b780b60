/*---------------------------------------------------------------------------*\
Class
    Foam::couplingLimit

Description
    The time-step limit of the fluid-particle coupling, from the particles'
    drag relaxation time tau = m/beta and fluid fraction alpha, over all
    ranks: -tau ln(1 - 2 alpha^2) for alpha < 0.707, none above (the law and
    its derivation: libthermalDEM/dem/collectiveResponse.hpp). It bounds

      the CFD step      when the fluid's response to a dense cell's collective
                        motion is frozen over it (collectiveResponse no)
      the DEM step      when the response is applied at every DEM step
                        (collectiveResponse yes, the default)

    check() refuses a step above it (a stop request naming the limit and the
    remedies), unless allowUnstableCoupling is set (then a warning with the
    ratio); the limit is assessed and checked at start-up and at every CFD
    step, and printed once.
\*---------------------------------------------------------------------------*/
#ifndef couplingLimit_H
#define couplingLimit_H

#include "dictionary.H"
#include "runStop.H"

#include "thermalDEM/dem/particles.hpp"

#include <vector>

namespace Foam
{

class couplingLimit
{
public:

    struct limits
    {
        scalar limit = GREAT;           // [s]
        scalar alpha = 1;               // the binding particle's fluid fraction
        scalar tau = GREAT;             // and its m/beta [s]
    };

private:

    const bool response_;           // collectiveResponse
    const bool allowUnstable_;      // allowUnstableCoupling
    limits now_;
    bool printed_ = false;
    bool warned_ = false;           // the last check was above the limit (allowUnstableCoupling)

public:

    couplingLimit(bool response, bool allowUnstable)
    :
        response_(response),
        allowUnstable_(allowUnstable)
    {}

    //- The limits of the owned particles' state (collective in parallel)
    void assess(const thermalDEM::Particles& P, const std::vector<double>& eps);

    const limits& current() const { return now_; }

    //- The largest CFD step the coupling allows (GREAT with the response on) [s]
    scalar maxDeltaT() const { return response_ ? GREAT : now_.limit; }

    //- Refuse (stop request) a CFD step dt or DEM step demDt above the selected scheme's
    //  limit; prints the limits the first time
    void check(scalar dt, scalar demDt, runStop& stop, const dictionary& dict);
};

} // namespace Foam

#endif
