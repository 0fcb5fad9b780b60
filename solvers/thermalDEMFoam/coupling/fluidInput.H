/*---------------------------------------------------------------------------*\
Function
    Foam::readCarrierFluid

Description
    The fluid's properties from constant/transportProperties, checked before
    anything divides by them: nu > 0 [m2/s] (the viscosity model's field,
    volume-averaged), and, with an energy equation, rho > 0 [kg/m3],
    Cp > 0 [J/(kg K)] and kappa > 0 [W/(m K)]; without one, rho (1 when not
    given) only scales the reported forces and must be > 0 too. A value that
    is not finite and positive stops with a FatalIOError naming the file,
    the keyword, the value and what is valid. The fluid temperature field
    is checked > 0 K and at most 5000 K in its cells and on every patch (an
    inlet below 0 K, a typing error such as 1e300).
\*---------------------------------------------------------------------------*/
#ifndef fluidInput_H
#define fluidInput_H

#include "fluidParticleExchange.H"
#include "singlePhaseTransportModel.H"

namespace Foam
{

carrierFluid readCarrierFluid
(
    const singlePhaseTransportModel& transport,
    const fvMesh& mesh,
    bool withEnergy
);

//- The fluid temperature (0/T at the start time): every cell and boundary value finite,
//  > 0 [K] and at most thermalDEM::maxTemperature, else a FatalError naming the file, the patch (or cell) and the value
void checkFluidTemperature(const volScalarField& T);

} // namespace Foam

#endif
