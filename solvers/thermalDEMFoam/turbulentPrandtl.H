// turbulentPrandtl.H: the turbulent Prandtl number Prt of the energy equation's turbulent
// diffusivity nut/Prt, keyword Prt of constant/transportProperties; 0.85 when not given.
// Read by createFields.H and the wallNusseltTemperature condition, which must agree on it:
// its default is written only here.
#ifndef turbulentPrandtl_H
#define turbulentPrandtl_H

#include "dictionary.H"

namespace Foam
{

inline scalar turbulentPrandtl(const dictionary& transportProperties)
{
    return transportProperties.getOrDefault<scalar>("Prt", 0.85);
}

} // namespace Foam

#endif
