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
    if (allowUnstable_) return;
    if (!response_ && dt > l.frozenResponse)
    {
        stop.request(FUNCTION_NAME, [=](Ostream& os)
        {
            os  << "the CFD deltaT " << dt << " exceeds the coupling limit "
                << l.frozenResponse << " s = -(m/beta) ln(1 - 2 alpha^2) at the particle with"
                << " fluid fraction " << l.alphaFrozen << " and m/beta " << l.tauFrozen
                << " s: with collectiveResponse no the collective motion of its cell grows"
                << " from step to step." << nl
                << "    Remedies: collectiveResponse yes (the default), a CFD deltaT <= "
                << l.frozenResponse << ", or allowUnstableCoupling yes. ";
        }, &dict);
    }
    else if (response_ && demDt > l.demStep)
    {
        stop.request(FUNCTION_NAME, [=](Ostream& os)
        {
            os  << "demDeltaT " << demDt << " exceeds the coupling limit " << l.demStep
                << " s = -(m/beta) ln(1 - 2 alpha^2) (fluid fraction " << l.alphaFrozen
                << ", m/beta " << l.tauFrozen << " s) of the fluid's response to the collective"
                << " motion of a cell, applied at every DEM step." << nl
                << "    Remedies: a smaller demDeltaT, or allowUnstableCoupling yes. ";
        }, &dict);
    }
}
