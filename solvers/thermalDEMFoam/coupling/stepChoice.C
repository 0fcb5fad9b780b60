#include "stepChoice.H"

#include "Ostream.H"
#include "scalar.H"

#include <cmath>


namespace
{

// Round-off allowed when a step is compared with a multiple of another (relative)
const Foam::scalar wholeTol = 1e-9;

}


void Foam::stepChoice::setLimit(scalar limit, const word& bound)
{
    limit_ = limit;
    limitBound_ = bound;
}


Foam::chosenSteps Foam::stepChoice::forDeltaT(scalar dt, const word& cfdBound) const
{
    chosenSteps c;
    c.cfd = dt;
    c.cfdBound = cfdBound;
    if (input_.subSteps > 0)
    {
        c.n = input_.subSteps;
        c.dem = dt/c.n;
        c.demBound = "demSubSteps";
    }
    else if (input_.automatic)
    {
        // the fewest DEM steps that keep each within the limit
        c.n = label(std::ceil(dt/limit_*(1 - wholeTol)));
        if (c.n < 1) c.n = 1;
        c.dem = dt/c.n;
        c.demBound = limitBound_;
    }
    else
    {
        const scalar ratio = dt/input_.demDeltaT;
        c.n = label(std::round(ratio));
        if (c.n < 1 || std::abs(ratio - c.n) > 1e-6*ratio) c.n = 0;
        c.dem = input_.demDeltaT;
        c.demBound = "demDeltaT";
    }
    return c;
}


Foam::chosenSteps Foam::stepChoice::adjust
(
    scalar courant,
    scalar maxDeltaT,
    scalar coupling
) const
{
    scalar dt = courant;
    word bound = "Courant";
    if (maxDeltaT <= dt) { dt = maxDeltaT; bound = "maxDeltaT"; }
    if (coupling <= dt) { dt = coupling; bound = "coupling"; }
    if (input_.subSteps > 0)
    {
        // N sub-steps each within the advisor's limit
        const scalar cap = input_.subSteps*limit_;
        if (cap < dt) { dt = cap; bound = limitBound_; }
        return forDeltaT(dt, bound);
    }
    // round down to a whole number of DEM steps, at least one
    const scalar d = fixedStep();
    if (!(d < VGREAT)) return forDeltaT(dt, bound);     // no particles anywhere: no limit
    label n = label(std::floor(dt/d*(1 + wholeTol)));
    if (n < 1)
    {
        n = 1;
        bound = fixedBound();
    }
    chosenSteps c;
    c.cfd = n*d;
    c.n = n;
    c.dem = d;
    c.cfdBound = bound;
    c.demBound = fixedBound();
    return c;
}


void Foam::stepChoice::log(const chosenSteps& c, Ostream& os)
{
    if
    (
        c.cfd == last_.cfd && c.n == last_.n && c.dem == last_.dem
     && c.cfdBound == last_.cfdBound && c.demBound == last_.demBound
    )
    {
        return;
    }
    os  << "thermalDEM: steps: CFD " << c.cfd << " s (bound: " << c.cfdBound << "), "
        << c.n << " x DEM " << c.dem << " s (bound: " << c.demBound << ")" << nl;
    last_ = c;
}
