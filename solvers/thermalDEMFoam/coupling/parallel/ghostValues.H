/*---------------------------------------------------------------------------*\
Function
    Foam::exchangeGhostValues

Description
    Per-particle values between owners and their ghosts, one direction over
    the halo's neighbours: owner to ghosts (each owner's values, in its send
    order, assigned to the ghosts, in their received order) or ghosts to
    owner (added). width doubles per particle, indexed like the DEM's arrays;
    non-blocking point to point with the sizes both sides know from the last
    ghost exchange, so no size is exchanged.
\*---------------------------------------------------------------------------*/
#ifndef ghostValues_H
#define ghostValues_H

#include "halo.H"

namespace Foam
{

void exchangeGhostValues
(
    const std::vector<halo::neighbourDomain>& domains,
    std::vector<double>& v,
    int width,
    bool toGhosts,
    int tag
);

} // namespace Foam

#endif
