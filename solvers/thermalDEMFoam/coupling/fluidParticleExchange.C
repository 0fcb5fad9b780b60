#include "fluidParticleExchange.H"
#include "vectorConversion.H"

#include "thermalDEM/exchange/particleForces.hpp"
#include "thermalDEM/exchange/particleHeat.hpp"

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
    g3_(toVec3(g)),
    heat_(heat)
{}


void Foam::fluidParticleExchange::coefficients
(
    const thermalDEM::Particles& P,
    const thermalDEM::System::CouplingFields& c,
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

    const scalar Pr = heat_ ? prandtl(fluid_.rho, fluid_.nu, fluid_.Cp, fluid_.kappa) : 1;
    for (std::size_t i = 0; i < n; ++i)
    {
        const double d = 2*P.radius[i];
        const double slip = mag(Uf[i] - toVector(P.v[i]));
        const DragInput in{d, values.eps[i], slip, fluid_.rho, fluid_.nu};
        c.beta[i] = models_.drag(in);
        values.Re[i] = particleReynolds(in);
        c.hS[i] = 0;        // convection is exchanged through qExt, see particleLoads()

        if (heat_)
        {
            const double Nu = models_.nusselt(values.Re[i], Pr, values.eps[i]);
            values.h[i] = heatTransferCoefficient(Nu, fluid_.kappa, d);
            const double hS = surfaceConductance(values.h[i], d);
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
    const thermalDEM::Particles& P,
    const thermalDEM::System::CouplingFields& c,
    const std::vector<vector>& Uf,
    const std::vector<vector>& gradpf,
    const std::vector<scalar>& Tf,
    const std::vector<double>& G,
    scalar dt,
    scalar& heatIn
) const
{
    using namespace thermalDEM::exchange;
    for (std::size_t i = 0; i < c.n; ++i)
    {
        c.uFluid[i] = toVec3(Uf[i]);
        // p is kinematic and excludes the hydrostatic head: the full gradient carries buoyancy
        const thermalDEM::Vec3 gradP = fullPressureGradient(fluid_.rho, toVec3(gradpf[i]), g3_);
        c.fExt[i] = pressureGradientForce(2*P.radius[i], gradP);
        // heat: what the fluid's implicit sink took, KT T - KTTp, particle by particle
        c.qExt[i] = heat_ ? convectiveHeatRate(G[i], Tf[i], P.T[i]) : 0;
        heatIn += c.qExt[i]*dt;
    }
}


void Foam::fluidParticleExchange::depositImpulses
(
    const particleCellMap& map,
    const std::vector<thermalDEM::Vec3>& impulse,
    std::size_t nOwned,
    scalar dt,
    volVectorField& Fd
)
{
    const scalarField& V = Fd.mesh().V();
    Fd.primitiveFieldRef() = Zero;
    // the owned particles' impulses, and the ghosts' from their owners
    std::vector<double> J(3*map.size(), 0.0);
    for (std::size_t i = 0; i < nOwned; ++i)
    {
        J[3*i] = impulse[i].x;
        J[3*i + 1] = impulse[i].y;
        J[3*i + 2] = impulse[i].z;
    }
    map.deposit(J, 3, [&](label c, scalar weight, const double* j)
    {
        const vector Ji(j[0], j[1], j[2]);
        Fd[c] -= weight*Ji/(dt*V[c]);
    });
}
