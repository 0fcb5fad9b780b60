#include "thermalDEM/dem/integrator.hpp"

namespace thermalDEM {

namespace {

// Half kick of particle i: v += h (f/m + g), drag exactly; omega += h torque/I.
inline void kick(Particles& p, std::size_t i, double h, const Vec3& g)
{
    const double im = p.invMass[i];
    const Vec3 a = im * p.f[i] + g;
    const double b = p.beta[i];
    if (b == 0)
    {
        p.v[i] += h * a;
    }
    else
    {
        // dv/dt = a + k (u_f - v), k = beta/m, integrated exactly over h with a frozen.
        const double k = b * im;
        const Vec3 dv = (h * relaxWeight(k * h)) * (a + k * (p.uFluid[i] - p.v[i]));
        p.v[i] += dv;
        p.fluidImpulse[i] += p.mass[i] * dv - h * (p.f[i] + p.mass[i] * g);
    }
    p.omega[i] += (h * p.invInertia[i]) * p.torque[i];
}

// Temperature of particle i over dt with the heat rate Q of this step.
inline void heat(Particles& p, std::size_t i, double dt, TemperatureIntegrator integrator)
{
    if (integrator == TemperatureIntegrator::explicitEuler)
    {
        // seed eq. 14: T += dt/(m c) (sum H (T_j - T_i) + hS (T_f - T_i) + other heat rates)
        const double qc = p.hS[i] * (p.TFluid[i] - p.T[i]);
        p.T[i] += dt * p.invHeatCapacity[i] * (p.Q[i] + qc);
        p.fluidHeat[i] += dt * qc;
    }
    else
    {
        // m c dT/dt = Q + hS (T_f - T): exact for the linear convective relaxation, Q frozen.
        const double ic = p.invHeatCapacity[i];
        const double gr = p.hS[i] * ic;
        const double dT = dt * relaxWeight(gr * dt) * (p.Q[i] * ic + gr * (p.TFluid[i] - p.T[i]));
        p.T[i] += dT;
        p.fluidHeat[i] += dT / ic - dt * p.Q[i];
    }
}

} // namespace

const Selector<TemperatureIntegrator>& temperatureIntegrators()
{
    static const Selector<TemperatureIntegrator> s(
        "temperatureIntegrator",
        {{"explicit", TemperatureIntegrator::explicitEuler},
         {"exponential", TemperatureIntegrator::exponential}});
    return s;
}

bool kickDrift(Particles& p, double dt, const Vec3& gravity, const Vec3* xBuild, double halfSkin2)
{
    const double h = 0.5 * dt;
    const Vec3 g = gravity;
    bool moved = xBuild == nullptr;
    const std::size_t n = p.nOwned;
    for (std::size_t i = 0; i < n; ++i)
    {
        kick(p, i, h, g);
        p.x[i] += dt * p.v[i];
        if (xBuild) moved |= norm2(p.x[i] - xBuild[i]) > halfSkin2;
        // the old forces are used up: start this step's sums
        p.f[i] = p.fExt[i];
        p.torque[i] = Vec3{};
        p.Q[i] = p.qExt[i];
    }
    return moved;
}

void kickHeat(Particles& p, double dt, const Vec3& gravity, TemperatureIntegrator integrator)
{
    const double h = 0.5 * dt;
    const Vec3 g = gravity;
    const std::size_t n = p.nOwned;
    for (std::size_t i = 0; i < n; ++i)
    {
        kick(p, i, h, g);
        heat(p, i, dt, integrator);
    }
}

void holdStep(Particles& p, double dt)
{
    for (std::size_t i = 0; i < p.nOwned; ++i)
    {
        p.fluidImpulse[i] = (p.beta[i] * dt) * (p.uFluid[i] - p.v[i]);
        p.T[i] += p.qExt[i] * dt * p.invHeatCapacity[i];
    }
}

} // namespace thermalDEM
