/*---------------------------------------------------------------------------*\
Class
    Foam::couplingLimit

Description
    The time-step limits of the fluid-particle coupling, from the particles'
    drag relaxation time tau = m/beta and fluid fraction alpha (the laws:
    libthermalDEM/dem/collectiveResponse.hpp), over all ranks:

      frozen response   the CFD step at which the collective mode of a dense
                        cell grows when the fluid's response to it is frozen
                        over the CFD step: -tau ln(1 - 2 alpha^2), alpha < 0.707
                        (collectiveResponse no)
      DEM step          the response applied at every DEM step is explicit
                        there, with the same bound on the DEM step
                        (collectiveResponse yes, the default)

    check() refuses the step that exceeds the limit of the selected scheme
    (a stop request naming the limit and the remedies), unless
    allowUnstableCoupling is set (then a warning with the ratio); the limits
    are assessed and checked at start-up and at every CFD step, and printed
    once. Both are the same law, -tau ln(1 - 2 alpha^2): one bounds the CFD
    step, the other the DEM step, depending on the scheme.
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
        scalar frozenResponse = GREAT;  // [s]
        scalar demStep = GREAT;         // [s]
        scalar alphaFrozen = 1;         // the binding particle's fluid fraction (frozen)
        scalar tauFrozen = GREAT;       // and its m/beta [s]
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
    scalar maxDeltaT() const { return response_ ? GREAT : now_.frozenResponse; }

    //- Refuse (stop request) a CFD step dt or DEM step demDt above the selected scheme's
    //  limit; prints the limits the first time
    void check(scalar dt, scalar demDt, runStop& stop, const dictionary& dict);
};

} // namespace Foam

#endif
