/*---------------------------------------------------------------------------*\
Class
    Foam::particleFlux

Description
    What particles carry across the boundary of the bed: their number, mass,
    heat (m c T) and momentum (m v), summed over particles and ranks. The
    escape patches count what leaves, the injection what enters; bed.dat's
    balance takes both.
\*---------------------------------------------------------------------------*/
#ifndef particleFlux_H
#define particleFlux_H

#include "vectorConversion.H"

#include "PstreamReduceOps.H"
#include "vector.H"

#include "thermalDEM/dem/particles.hpp"

namespace Foam
{

struct particleFlux
{
    label n = 0;
    scalar mass = 0;            // [kg]
    scalar heat = 0;            // sum m c T [J]
    vector momentum = Zero;     // sum m v [kg m/s]

    //- Count particle i of P as it is now
    void add(const thermalDEM::Particles& P, std::size_t i)
    {
        n += 1;
        mass += P.mass[i];
        heat += P.T[i]/P.invHeatCapacity[i];
        momentum += P.mass[i]*toVector(P.v[i]);
    }

    //- Sum over the ranks (collective)
    void reduce()
    {
        Foam::reduce(n, sumOp<label>());
        Foam::reduce(mass, sumOp<scalar>());
        Foam::reduce(heat, sumOp<scalar>());
        Foam::reduce(momentum, sumOp<vector>());
    }

    void operator+=(const particleFlux& f)
    {
        n += f.n;
        mass += f.mass;
        heat += f.heat;
        momentum += f.momentum;
    }
};

} // namespace Foam

#endif
