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
        // the same law bounds the CFD step (response frozen over it) and the DEM step
        // (response applied at every DEM step)
        const scalar f = thermalDEM::frozenResponseLimit(tau, eps[i]);
        if (f < l.frozenResponse)
        {
            l.frozenResponse = f;
            l.alphaFrozen = eps[i];
            l.tauFrozen = tau;
        }
    }
    // the binding particle over all ranks: the rank with the smallest limit reports it
    const scalar fMin = returnReduce(l.frozenResponse, minOp<scalar>());
    if (l.frozenResponse != fMin)
    {
        l.alphaFrozen = -GREAT;
        l.tauFrozen = -GREAT;
    }
    reduce(l.alphaFrozen, maxOp<scalar>());
    reduce(l.tauFrozen, maxOp<scalar>());
    l.frozenResponse = fMin;
    l.demStep = fMin;
    if (!std::isfinite(l.frozenResponse)) l.frozenResponse = GREAT;
    if (!std::isfinite(l.demStep)) l.demStep = GREAT;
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
    if (!printed_)
    {
        printed_ = true;
        Info<< "thermalDEM: coupling limits (collectiveResponse "
            << (response_ ? "yes" : "no") << ")" << nl
            << "    CFD step, fluid response frozen over it   ";
        if (l.frozenResponse < GREAT)
        {
            Info<< l.frozenResponse << " s (alpha " << l.alphaFrozen << ", m/beta "
                << l.tauFrozen << " s)";
        }
        else
        {
            Info<< "none (every fluid fraction >= 0.707)";
        }
        Info<< (response_ ? "" : "   <- applies") << nl
            << "    DEM step, response at every DEM step      ";
        if (l.demStep < GREAT) Info<< l.demStep << " s"; else Info<< "none";
        Info<< (response_ ? "   <- applies" : "") << nl << endl;
    }
    const bool above =
        (!response_ && dt > l.frozenResponse) || (response_ && demDt > l.demStep);
    if (allowUnstable_)
    {
        // run on, but say so (once per run, and whenever the step passes the limit again)
        if (above && !warned_)
        {
            const scalar step = response_ ? demDt : dt;
            const scalar lim = response_ ? l.demStep : l.frozenResponse;
            WarningInFunction
                << "allowUnstableCoupling yes: the " << (response_ ? "DEM" : "CFD")
                << " step " << step << " s is " << step/lim << " x the coupling limit "
                << lim << " s" << nl << endl;
        }
        warned_ = above;
        return;
    }
    if (!response_ && dt > l.frozenResponse)
    {
        stop.request(FUNCTION_NAME, [=](Ostream& os)
        {
            os  << "the CFD deltaT " << dt << " s exceeds the coupling limit "
                << l.frozenResponse << " s = -(m/beta) ln(1 - 2 alpha^2) at the particle with"
                << " fluid fraction " << l.alphaFrozen << " and m/beta " << l.tauFrozen
                << " s: with collectiveResponse no the collective motion of its cell grows"
                << " from step to step." << nl
                << "    Remedies: collectiveResponse yes (the default), a CFD deltaT <= "
                << l.frozenResponse << " s (or adjustTimeStep yes, which keeps under it), or"
                << " allowUnstableCoupling yes. ";
        }, &dict);
    }
    else if (response_ && demDt > l.demStep)
    {
        stop.request(FUNCTION_NAME, [=](Ostream& os)
        {
            os  << "the DEM step " << demDt << " s exceeds the coupling limit " << l.demStep
                << " s = -(m/beta) ln(1 - 2 alpha^2) (fluid fraction " << l.alphaFrozen
                << ", m/beta " << l.tauFrozen << " s) of the fluid's response to the collective"
                << " motion of a cell, applied at every DEM step." << nl
                << "    Remedies: a smaller demDeltaT, or allowUnstableCoupling yes. ";
        }, &dict);
    }
}
