#include "fluidParticleExchange.H"
#include "vectorConversion.H"

#include "thermalDEM/exchange/particleForces.hpp"

#include <cmath>

namespace
{

// Laws written here, not (yet) library functions:

// Prandtl number rho nu Cp / kappa [-]; 1 without a thermal conductivity (no energy equation)
double prandtl(const Foam::carrierFluid& f)
{
    return f.kappa > 0 ? f.rho*f.nu*f.Cp/f.kappa : 1;
}

// Conductance over a CFD step of dt [W/K] with which the exact exponential solution of
// m c dT/dt = hS (T_f - T) exchanges heat: G = m c (1 - exp(-hS dt/(m c)))/dt, so that
// G (T_f - T) dt is what the particle gains over the step with T_f fixed. hS [W/K],
// mc = m c [J/K]; G -> hS as hS dt/(m c) -> 0 (below 1e-8, hS itself, to round-off).
double exponentialConductance(double hS, double mc, double dt)
{
    const double x = hS*dt/mc;
    return x > 1e-8 ? mc*(-std::expm1(-x))/dt : hS;
}

} // namespace


Foam::fluidParticleExchange::fluidParticleExchange
(
    const carrierFluid& fluid,
    const exchangeModels& models,
    const vector& g,
    bool heat
)
:
    fluid_(fluid),
    models_(models),
    g_(g),
    heat_(heat)
{}


void Foam::fluidParticleExchange::coefficients
(
    thermalDEM::Particles& P,
    const std::vector<vector>& Uf,
    particleCouplingValues& values,
    scalar dt
) const
{
    using namespace thermalDEM::exchange;
    const std::size_t n = P.nOwned;
    values.G.assign(n, 0);
    values.Re.assign(n, 0);
    values.h.assign(n, 0);

    const scalar Pr = prandtl(fluid_);
    for (std::size_t i = 0; i < n; ++i)
    {
        const double d = 2*P.radius[i];
        const double slip = mag(Uf[i] - toVector(P.v[i]));
        const DragInput in{d, values.eps[i], slip, fluid_.rho, fluid_.nu};
        P.beta[i] = models_.drag(in, models_.dragCoeffs);
        values.Re[i] = particleReynolds(in);
        P.hS[i] = 0;        // convection is exchanged through qExt, see particleLoads()

        if (heat_)
        {
            const double Nu = models_.nusselt(values.Re[i], Pr, values.eps[i]);
            values.h[i] = heatTransferCoefficient(Nu, fluid_.kappa, d);
            const double hS = values.h[i]*M_PI*d*d;
            values.G[i] = exponentialConductance(hS, 1/P.invHeatCapacity[i], dt);
        }
    }
}


void Foam::fluidParticleExchange::depositCoefficients
(
    const particleCellMap& map,
    const thermalDEM::Particles& P,
    const std::vector<double>& G,
    const volVectorField& U,
    volScalarField& Kd,
    volVectorField& Fd,
    volScalarField& KT,
    volScalarField& KTTp
) const
{
    // from the owned particles and the ghosts (their owners' beta, G and T)
    std::vector<double> c3(3*map.size(), 0.0);
    for (std::size_t i = 0; i < P.nOwned; ++i)
    {
        c3[3*i] = P.beta[i];
        c3[3*i + 1] = G[i];
        c3[3*i + 2] = P.T[i];
    }
    const scalarField& V = Kd.mesh().V();
    Kd.primitiveFieldRef() = Zero;
    KT.primitiveFieldRef() = Zero;
    KTTp.primitiveFieldRef() = Zero;
    map.deposit(c3, 3, [&](label c, scalar weight, const double* v)
    {
        const scalar w = weight/V[c];
        Kd[c] += w*v[0];
        KT[c] += w*v[1];
        KTTp[c] += w*v[1]*v[2];
    });
    // Explicit drag: the impulses of the last DEM sub-steps, with Kd U^n as the counterpart
    // of the implicit -Kd U the fluid equation carries (their difference vanishes at
    // steady state). Fd holds -sum w J/(dt V) since depositImpulses().
    Fd.primitiveFieldRef() += Kd.primitiveField()*U.oldTime().primitiveField();
    Kd.correctBoundaryConditions();
    Fd.correctBoundaryConditions();
    KT.correctBoundaryConditions();
    KTTp.correctBoundaryConditions();
}


void Foam::fluidParticleExchange::particleLoads
(
    thermalDEM::Particles& P,
    const std::vector<vector>& Uf,
    const std::vector<vector>& gradpf,
    const std::vector<scalar>& Tf,
    const std::vector<double>& G,
    scalar dt,
    scalar& heatIn
) const
{
    for (std::size_t i = 0; i < P.nOwned; ++i)
    {
        P.uFluid[i] = toVec3(Uf[i]);
        // pressure-gradient force with the hydrostatic part: p is kinematic and excludes
        // the hydrostatic head, so the full gradient is rho (grad p + g) (buoyancy)
        const vector gradP = fluid_.rho*(gradpf[i] + g_);
        const auto F = thermalDEM::exchange::pressureGradientForce
        (
            2*P.radius[i], {gradP.x(), gradP.y(), gradP.z()}
        );
        P.fExt[i] = {F[0], F[1], F[2]};
        // heat: what the fluid's implicit sink took, KT T - KTTp, particle by particle
        P.qExt[i] = heat_ ? G[i]*(Tf[i] - P.T[i]) : 0;
        heatIn += P.qExt[i]*dt;
    }
}


void Foam::fluidParticleExchange::holdParticles(thermalDEM::Particles& P, scalar dt)
{
    // held particles: the drag they resist with over the step; convective heat only
    for (std::size_t i = 0; i < P.nOwned; ++i)
    {
        P.fluidImpulse[i] = (P.beta[i]*dt)*(P.uFluid[i] - P.v[i]);
        P.T[i] += P.qExt[i]*dt*P.invHeatCapacity[i];
    }
}


void Foam::fluidParticleExchange::depositImpulses
(
    const particleCellMap& map,
    const thermalDEM::Particles& P,
    scalar dt,
    volVectorField& Fd
)
{
    const scalarField& V = Fd.mesh().V();
    Fd.primitiveFieldRef() = Zero;
    // the owned particles' impulses, and the ghosts' from their owners
    std::vector<double> J(3*map.size(), 0.0);
    for (std::size_t i = 0; i < P.nOwned; ++i)
    {
        J[3*i] = P.fluidImpulse[i].x;
        J[3*i + 1] = P.fluidImpulse[i].y;
        J[3*i + 2] = P.fluidImpulse[i].z;
    }
    map.deposit(J, 3, [&](label c, scalar weight, const double* j)
    {
        const vector Ji(j[0], j[1], j[2]);
        Fd[c] -= weight*Ji/(dt*V[c]);
    });
}
