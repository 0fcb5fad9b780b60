#include "couplingLimit.H"

#include "fvCFD.H"

#include "thermalDEM/dem/collectiveResponse.hpp"

#include <cmath>

void Foam::couplingLimit::assess
(
    const thermalDEM::Particles& P,
    const std::vector<double>& eps
)
{
    limits l;
    for (std::size_t i = 0; i < P.nOwned; ++i)
    {
        if (!(P.beta[i] > 0)) continue;
        const scalar tau = P.mass[i]/P.beta[i];
        const scalar f = thermalDEM::frozenResponseLimit(tau, eps[i]);
        if (f < l.limit)
        {
            l.limit = f;
            l.alpha = eps[i];
            l.tau = tau;
        }
    }
    // the binding particle over all ranks: the rank with the smallest limit reports it
    const scalar fMin = returnReduce(l.limit, minOp<scalar>());
    if (l.limit != fMin)
    {
        l.alpha = -GREAT;
        l.tau = -GREAT;
    }
    reduce(l.alpha, maxOp<scalar>());
    reduce(l.tau, maxOp<scalar>());
    l.limit = std::isfinite(fMin) ? fMin : GREAT;
    now_ = l;
}


void Foam::couplingLimit::check
(
    scalar dt,
    scalar demDt,
    runStop& stop,
    const dictionary& dict
)
{
    const limits l = now_;
    const word which = response_ ? "DEM" : "CFD";
    const scalar step = response_ ? demDt : dt;
    if (!printed_)
    {
        printed_ = true;
        Info<< "thermalDEM: coupling limit on the " << which << " step (collectiveResponse "
            << (response_ ? "yes: the fluid's response at every DEM step" :
                "no: the fluid's response frozen over the CFD step") << ") ";
        if (l.limit < GREAT)
        {
            Info<< l.limit << " s = -(m/beta) ln(1 - 2 alpha^2) (alpha " << l.alpha
                << ", m/beta " << l.tau << " s)";
        }
        else
        {
            Info<< "none (every fluid fraction >= 0.707)";
        }
        Info<< nl << endl;
    }
    const bool above = step > l.limit;
    if (allowUnstable_)
    {
        // run on, but say so (once per run, and whenever the step passes the limit again)
        if (above && !warned_)
        {
            WarningInFunction
                << "allowUnstableCoupling yes: the " << which << " step " << step << " s is "
                << step/l.limit << " x the coupling limit " << l.limit << " s" << nl << endl;
        }
        warned_ = above;
        return;
    }
    if (!above) return;
    if (!response_)
    {
        stop.request(FUNCTION_NAME, [=](Ostream& os)
        {
            os  << "the CFD deltaT " << dt << " s exceeds the coupling limit "
                << l.limit << " s = -(m/beta) ln(1 - 2 alpha^2) at the particle with"
                << " fluid fraction " << l.alpha << " and m/beta " << l.tau
                << " s: with collectiveResponse no the collective motion of its cell grows"
                << " from step to step." << nl
                << "    Remedies: collectiveResponse yes (the default), a CFD deltaT <= "
                << l.limit << " s (or adjustTimeStep yes, which keeps under it), or"
                << " allowUnstableCoupling yes. ";
        }, &dict);
    }
    else
    {
        stop.request(FUNCTION_NAME, [=](Ostream& os)
        {
            os  << "the DEM step " << demDt << " s exceeds the coupling limit " << l.limit
                << " s = -(m/beta) ln(1 - 2 alpha^2) (fluid fraction " << l.alpha
                << ", m/beta " << l.tau << " s) of the fluid's response to the collective"
                << " motion of a cell, applied at every DEM step." << nl
                << "    Remedies: a smaller demDeltaT, or allowUnstableCoupling yes. ";
        }, &dict);
    }
}
