#include "thermalDEM/dem/integrator.hpp"

#include <algorithm>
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

// The sweeps of the owned particles, in blocks of B particles so that the compiler can
// vectorise them: a particle's scalars (1/m, beta, ...) are first copied to each of its three
// components in small buffers, then the kicks and the drift run over the block's components
// (flat doubles, stride 1) and the temperature over its particles; a select stands for the
// branch on beta 0. Per particle the same operations as one particle at a time (how the
// compiler fuses multiply-adds may differ: round-off). Dry: no particle has drag or an
// external force (RelaxWeights::dry), so the kicks skip the fluid's arrays.
enum class Sweep { kickDrift, kickHeat, kickHeatKickDrift };

template<Sweep S, bool Exponential, bool Dry>
bool sweep(Particles& p, const RelaxWeights& w, double dt, const Vec3& gravity,
           const double* __restrict xb, double halfSkin2)
{
    constexpr std::size_t B = 128;
    alignas(64) double imq[3 * B], mq[3 * B], hiq[3 * B], kq[3 * B], wq[3 * B], bq[3 * B];
    alignas(64) double gq[3 * B];
    for (std::size_t c = 0; c < 3 * B; ++c)
        gq[c] = c % 3 == 0 ? gravity.x : c % 3 == 1 ? gravity.y : gravity.z;
    const double h = 0.5 * dt;
    const std::size_t n = p.nOwned;
    const double* __restrict invMass = p.invMass.data();
    const double* __restrict mass = p.mass.data();
    const double* __restrict invInertia = p.invInertia.data();
    const double* __restrict beta = p.beta.data();
    const double* __restrict kw = w.kickW.data();
    double* __restrict T = p.T.data();
    double* __restrict Q = p.Q.data();
    double* __restrict fh = p.fluidHeat.data();
    const double* __restrict hS = p.hS.data();
    const double* __restrict TF = p.TFluid.data();
    const double* __restrict invHeat = p.invHeatCapacity.data();
    const double* __restrict qe = p.qExt.data();
    const double* __restrict hw = w.heatW.data();
    int moved = 0;
    for (std::size_t i0 = 0; i0 < n; i0 += B)
    {
        const std::size_t nb = std::min(B, n - i0), mb = 3 * nb;
        for (std::size_t j = 0; j < nb; ++j)
        {
            const std::size_t i = i0 + j;
            const double im = invMass[i], hii = h * invInertia[i];
            for (std::size_t c = 3 * j; c < 3 * j + 3; ++c)
            {
                imq[c] = im;
                hiq[c] = hii;
            }
            if (Dry) continue;
            const double b = beta[i];
            for (std::size_t c = 3 * j; c < 3 * j + 3; ++c)
            {
                bq[c] = b; kq[c] = b * im; mq[c] = mass[i]; wq[c] = kw[i];
            }
        }
        // the block's components
        double* __restrict x = &p.x[i0].x;
        double* __restrict v = &p.v[i0].x;
        double* __restrict om = &p.omega[i0].x;
        double* __restrict f = &p.f[i0].x;
        double* __restrict tq = &p.torque[i0].x;
        double* __restrict fi = &p.fluidImpulse[i0].x;
        const double* __restrict fe = &p.fExt[i0].x;
        const double* __restrict uf = &p.uFluid[i0].x;
        // Half kick of component q: v += h (f/m + g), drag exactly; omega += h torque/I.
        //   dv/dt = a + k (u_f - v), k = beta/m, integrated exactly over h with a frozen:
        //   dv = h phi(k h) (a + k (u_f - v)); without drag (beta 0) dv = h a.
        auto kick = [&](std::size_t q)
        {
            const double a = imq[q] * f[q] + gq[q];
            if (Dry)
            {
                v[q] += h * a;
                om[q] += hiq[q] * tq[q];
                return;
            }
            const double dv = bq[q] == 0 ? h * a : wq[q] * (a + kq[q] * (uf[q] - v[q]));
            v[q] += dv;
            fi[q] = bq[q] == 0 ? fi[q] : fi[q] + (mq[q] * dv - h * (f[q] + mq[q] * gq[q]));
            om[q] += hiq[q] * tq[q];
        };
        if (S != Sweep::kickDrift)
        {
#pragma omp simd
            for (std::size_t q = 0; q < mb; ++q) kick(q);             // end of this step
#pragma omp simd
            for (std::size_t i = i0; i < i0 + nb; ++i)
            {
                // temperature over dt with the heat rate Q of this step
                if (!Exponential)
                {
                    // seed eq. 14: T += dt/(m c) (sum H (T_j - T_i) + hS (T_f - T_i) + others)
                    const double qc = hS[i] * (TF[i] - T[i]);
                    T[i] += dt * invHeat[i] * (Q[i] + qc);
                    fh[i] += dt * qc;
                }
                else
                {
                    // m c dT/dt = Q + hS (T_f - T): exact for the convective relaxation, Q frozen
                    const double ic = invHeat[i];
                    const double gr = hS[i] * ic;
                    const double dT = hw[i] * (Q[i] * ic + gr * (TF[i] - T[i]));
                    T[i] += dT;
                    fh[i] += dT / ic - dt * Q[i];
                }
            }
        }
        if (S == Sweep::kickHeat) continue;
        // the start of the next step: half kick, drift, the old forces used up
#pragma omp simd
        for (std::size_t q = 0; q < mb; ++q)
        {
            kick(q);
            x[q] += dt * v[q];
            f[q] = Dry ? 0.0 : fe[q];
            tq[q] = 0;
        }
        for (std::size_t i = i0; i < i0 + nb; ++i) Q[i] = qe[i];
        if (!xb) continue;
        for (std::size_t j = 0; j < nb; ++j)
        {
            const double* b = xb + 3 * (i0 + j);
            const double dx = x[3 * j] - b[0], dy = x[3 * j + 1] - b[1], dz = x[3 * j + 2] - b[2];
            moved |= dx * dx + dy * dy + dz * dz > halfSkin2;
        }
    }
    return moved;
}

template<Sweep S>
bool sweep(Particles& p, const RelaxWeights& w, double dt, const Vec3& gravity,
           TemperatureIntegrator integrator, const Vec3* xBuild, double halfSkin2)
{
    const double* xb = xBuild ? &xBuild->x : nullptr;
    if (w.dry)
        return integrator == TemperatureIntegrator::exponential
             ? sweep<S, true, true>(p, w, dt, gravity, xb, halfSkin2)
             : sweep<S, false, true>(p, w, dt, gravity, xb, halfSkin2);
    return integrator == TemperatureIntegrator::exponential
         ? sweep<S, true, false>(p, w, dt, gravity, xb, halfSkin2)
         : sweep<S, false, false>(p, w, dt, gravity, xb, halfSkin2);
}

} // namespace

void refreshWeights(const Particles& p, double dt, TemperatureIntegrator integrator,
                    RelaxWeights& w)
{
    const double h = 0.5 * dt;
    const std::size_t n = p.nOwned;
    prepare(w, n, h, dt);
    const bool exponential = integrator == TemperatureIntegrator::exponential;
    bool dry = true;
    for (std::size_t i = 0; i < n; ++i)
    {
        dry = dry && p.beta[i] == 0 && p.fExt[i].x == 0 && p.fExt[i].y == 0 && p.fExt[i].z == 0;
        // h phi(k h) and dt phi(g dt), from the store when the rate is the one they came from
        const double k = p.beta[i] * p.invMass[i];
        if (w.k[i] != k) { w.k[i] = k; w.kickW[i] = h * relaxWeight(k * h); }
        if (!exponential) continue;
        const double g = p.hS[i] * p.invHeatCapacity[i];
        if (w.g[i] != g) { w.g[i] = g; w.heatW[i] = dt * relaxWeight(g * dt); }
    }
    w.dry = dry;
}

const Selector<TemperatureIntegrator>& temperatureIntegrators()
{
    static const Selector<TemperatureIntegrator> s(
        "temperatureIntegrator",
        {{"explicit", TemperatureIntegrator::explicitEuler},
         {"exponential", TemperatureIntegrator::exponential}});
    return s;
}

bool kickDrift(Particles& p, double dt, const Vec3& gravity, const Vec3* xBuild, double halfSkin2,
               const RelaxWeights& w)
{
    // (the temperature integrator plays no part in a kick and a drift)
    return sweep<Sweep::kickDrift>(p, w, dt, gravity, TemperatureIntegrator::explicitEuler,
                                   xBuild, halfSkin2) || xBuild == nullptr;
}

void kickHeat(Particles& p, double dt, const Vec3& gravity, TemperatureIntegrator integrator,
              const RelaxWeights& w)
{
    sweep<Sweep::kickHeat>(p, w, dt, gravity, integrator, nullptr, 0);
}

bool kickHeatKickDrift(Particles& p, double dt, const Vec3& gravity,
                       TemperatureIntegrator integrator, const Vec3* xBuild, double halfSkin2,
                       const RelaxWeights& w)
{
    return sweep<Sweep::kickHeatKickDrift>(p, w, dt, gravity, integrator, xBuild, halfSkin2)
        || xBuild == nullptr;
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
