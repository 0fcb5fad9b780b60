#include "thermalDEM/dem/integrator.hpp"

#include <limits>

namespace thermalDEM {

namespace {

// Size the weights for n particles and forget them all when the step changed.
void prepare(RelaxWeights& w, std::size_t n, double h, double dt)
{
    if (w.h != h || w.dt != dt || w.k.size() < n)
    {
        const double nan = std::numeric_limits<double>::quiet_NaN();   // never equal: recompute
        w.k.assign(n, nan); w.kickW.assign(n, 0);
        w.g.assign(n, nan); w.heatW.assign(n, 0);
        w.h = h; w.dt = dt;
    }
}

// h phi(k h) of particle i, from the store when its rate is the one it was computed from.
inline double kickWeight(RelaxWeights& w, std::size_t i, double k, double h)
{
    if (w.k[i] != k) { w.k[i] = k; w.kickW[i] = h * relaxWeight(k * h); }
    return w.kickW[i];
}

inline double heatWeight(RelaxWeights& w, std::size_t i, double g, double dt)
{
    if (w.g[i] != g) { w.g[i] = g; w.heatW[i] = dt * relaxWeight(g * dt); }
    return w.heatW[i];
}

// Half kick of particle i: v += h (f/m + g), drag exactly; omega += h torque/I.
inline void kick(Particles& p, std::size_t i, double h, const Vec3& g, RelaxWeights& w)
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
        const Vec3 dv = kickWeight(w, i, k, h) * (a + k * (p.uFluid[i] - p.v[i]));
        p.v[i] += dv;
        p.fluidImpulse[i] += p.mass[i] * dv - h * (p.f[i] + p.mass[i] * g);
    }
    p.omega[i] += (h * p.invInertia[i]) * p.torque[i];
}

// Temperature of particle i over dt with the heat rate Q of this step.
inline void heat(Particles& p, std::size_t i, double dt, TemperatureIntegrator integrator,
                 RelaxWeights& w)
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
        const double dT = heatWeight(w, i, gr, dt) * (p.Q[i] * ic + gr * (p.TFluid[i] - p.T[i]));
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

bool kickDrift(Particles& p, double dt, const Vec3& gravity, const Vec3* xBuild, double halfSkin2,
               RelaxWeights& w)
{
    const double h = 0.5 * dt;
    const Vec3 g = gravity;
    bool moved = xBuild == nullptr;
    const std::size_t n = p.nOwned;
    prepare(w, n, h, dt);
    for (std::size_t i = 0; i < n; ++i)
    {
        kick(p, i, h, g, w);
        p.x[i] += dt * p.v[i];
        if (xBuild) moved |= norm2(p.x[i] - xBuild[i]) > halfSkin2;
        // the old forces are used up: start this step's sums
        p.f[i] = p.fExt[i];
        p.torque[i] = Vec3{};
        p.Q[i] = p.qExt[i];
    }
    return moved;
}

void kickHeat(Particles& p, double dt, const Vec3& gravity, TemperatureIntegrator integrator,
              RelaxWeights& w)
{
    const double h = 0.5 * dt;
    const Vec3 g = gravity;
    const std::size_t n = p.nOwned;
    prepare(w, n, h, dt);
    for (std::size_t i = 0; i < n; ++i)
    {
        kick(p, i, h, g, w);
        heat(p, i, dt, integrator, w);
    }
}

bool kickHeatKickDrift(Particles& p, double dt, const Vec3& gravity,
                       TemperatureIntegrator integrator, const Vec3* xBuild, double halfSkin2,
                       RelaxWeights& w)
{
    const double h = 0.5 * dt;
    const Vec3 g = gravity;
    bool moved = xBuild == nullptr;
    const std::size_t n = p.nOwned;
    prepare(w, n, h, dt);
    for (std::size_t i = 0; i < n; ++i)
    {
        kick(p, i, h, g, w);                // end of this step
        heat(p, i, dt, integrator, w);
        kick(p, i, h, g, w);                // start of the next
        p.x[i] += dt * p.v[i];
        if (xBuild) moved |= norm2(p.x[i] - xBuild[i]) > halfSkin2;
        p.f[i] = p.fExt[i];
        p.torque[i] = Vec3{};
        p.Q[i] = p.qExt[i];
    }
    return moved;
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
