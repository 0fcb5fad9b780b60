/*---------------------------------------------------------------------------*\
Class
    Foam::fluidParticleExchange

Description
    Momentum and heat between the fluid and each particle, and their cell
    sources for the fluid equations:

      coefficients  drag coefficient beta_i (the drag law), Re_i, h_i (the
                    Nusselt law) and the exponential-integrator conductance
                    G_i = m c (1 - exp(-hS dt/(m c)))/dt over the CFD step
      deposit       Kd   = sum_i w beta_i / V         implicit drag  [kg/m3/s]
                    Fd   = Kd U^n - sum_i w J_i /(dt V)  explicit    [N/m3]
                    KT   = sum_i w G_i / V            implicit heat  [W/m3/K]
                    KTTp = sum_i w G_i T_i / V        explicit heat  [W/m3]
      particleLoads pressure-gradient force (with buoyancy) and the heat
                    rate q_i = G_i (T_f,i - T_i) the fluid's sink took

    Heat is exchanged exactly: the fluid takes G_i implicitly and the
    particle receives the same amount, so what the particles gain equals
    what the fluid loses to round-off, at any dt. Momentum: the impulses of
    one step are deposited explicitly in the next, and Kd (U^n - U) adds
    implicit stability (zero at steady state).
\*---------------------------------------------------------------------------*/
#ifndef fluidParticleExchange_H
#define fluidParticleExchange_H

#include "volFields.H"

#include "cloudSettings.H"
#include "particleCellMap.H"
#include "particleCouplingValues.H"

#include "thermalDEM/dem/system.hpp"

#include <vector>

namespace Foam
{

//- Properties of the carrier fluid (SI), from constant/transportProperties
struct carrierFluid
{
    scalar rho = 1;      // [kg/m3]
    scalar nu = 0;       // [m2/s]
    scalar Cp = 0;       // [J/(kg K)]
    scalar kappa = 0;    // [W/(m K)]
};

class fluidParticleExchange
{
    const carrierFluid fluid_;
    const exchangeModels models_;
    const thermalDEM::Vec3 g3_;     // gravity [m/s2]
    const bool heat_;               // an energy equation (fluid T) is solved

public:

    fluidParticleExchange
    (
        const carrierFluid& fluid,
        const exchangeModels& models,
        const vector& g,
        bool heat
    );

    //- beta, Re, h and G of the owned particles, from the fluid velocity at them (Uf)
    void coefficients
    (
        const thermalDEM::Particles& P,
        const thermalDEM::System::CouplingFields& c,
        const std::vector<vector>& Uf,
        particleCouplingValues& values,
        scalar dt
    ) const;

    //- Kd, KT, KTTp from beta, G, T; Fd (holding the impulses) gets Kd U^n added
    void depositCoefficients
    (
        const particleCellMap& map,
        const thermalDEM::Particles& P,
        const std::vector<double>& G,
        const volVectorField& U,
        volScalarField& Kd,
        volVectorField& Fd,
        volScalarField& KT,
        volScalarField& KTTp
    ) const;

    //- Fluid velocity, pressure-gradient force and heat rate at the owned particles, from
    //  the fluid state at them; adds the heat to the particles over dt to heatIn [J]
    void particleLoads
    (
        const thermalDEM::Particles& P,
        const thermalDEM::System::CouplingFields& c,
        const std::vector<vector>& Uf,
        const std::vector<vector>& gradpf,
        const std::vector<scalar>& Tf,
        const std::vector<double>& G,
        scalar dt,
        scalar& heatIn
    ) const;

    //- Fd = -sum_i w J_i /(dt V): the impulses of the DEM sub-steps (the first nOwned of
    //  impulse are the owned particles')
    static void depositImpulses
    (
        const particleCellMap& map,
        const std::vector<thermalDEM::Vec3>& impulse,
        std::size_t nOwned,
        scalar dt,
        volVectorField& Fd
    );
};

} // namespace Foam

#endif
