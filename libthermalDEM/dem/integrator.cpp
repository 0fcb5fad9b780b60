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

// The owned particles' arrays as flat doubles (3 per Vec3) for the sweeps below:
// component-wise arithmetic, selects instead of branches. (GCC 12 does not vectorise these
// sweeps all the same: the stride-3 accesses; the selects keep the loop free of branches.)
struct Arrays
{
    double* __restrict x; double* __restrict v; double* __restrict om;
    double* __restrict f; double* __restrict tq; double* __restrict fi;
    const double* __restrict fe; const double* __restrict uf;
    const double* __restrict im; const double* __restrict ms; const double* __restrict ii;
    const double* __restrict be;
    double* __restrict T; double* __restrict Q; double* __restrict fh;
    const double* __restrict hS; const double* __restrict TF; const double* __restrict ic;
    const double* __restrict qe;
    const double* __restrict kw; const double* __restrict hw;

    Arrays(Particles& p, const RelaxWeights& w)
    :
        x(&p.x.data()->x), v(&p.v.data()->x), om(&p.omega.data()->x), f(&p.f.data()->x),
        tq(&p.torque.data()->x), fi(&p.fluidImpulse.data()->x), fe(&p.fExt.data()->x),
        uf(&p.uFluid.data()->x), im(p.invMass.data()), ms(p.mass.data()),
        ii(p.invInertia.data()), be(p.beta.data()), T(p.T.data()), Q(p.Q.data()),
        fh(p.fluidHeat.data()), hS(p.hS.data()), TF(p.TFluid.data()),
        ic(p.invHeatCapacity.data()), qe(p.qExt.data()), kw(w.kickW.data()),
        hw(w.heatW.data())
    {}
};

// Half kick of particle i: v += h (f/m + g), drag exactly; omega += h torque/I.
//   dv/dt = a + k (u_f - v), k = beta/m, integrated exactly over h with a frozen:
//   dv = h phi(k h) (a + k (u_f - v)); without drag (beta 0) dv = h a.
__attribute__((always_inline)) inline void kick(const Arrays& A, std::size_t i, double h,
                                                const double* g)
{
    const double im = A.im[i], b = A.be[i], k = b * im, m = A.ms[i], w = A.kw[i];
    for (int c = 0; c < 3; ++c)
    {
        const std::size_t q = 3 * i + c;
        const double a = im * A.f[q] + g[c];
        const double dv = b == 0 ? h * a : w * (a + k * (A.uf[q] - A.v[q]));
        A.v[q] += dv;
        A.fi[q] = b == 0 ? A.fi[q] : A.fi[q] + (m * dv - h * (A.f[q] + m * g[c]));
    }
    const double hi = h * A.ii[i];
    for (int c = 0; c < 3; ++c) A.om[3 * i + c] += hi * A.tq[3 * i + c];
}

// Temperature of particle i over dt with the heat rate Q of this step.
template<bool Exponential>
__attribute__((always_inline)) inline void heat(const Arrays& A, std::size_t i, double dt)
{
    if (!Exponential)
    {
        // seed eq. 14: T += dt/(m c) (sum H (T_j - T_i) + hS (T_f - T_i) + other heat rates)
        const double qc = A.hS[i] * (A.TF[i] - A.T[i]);
        A.T[i] += dt * A.ic[i] * (A.Q[i] + qc);
        A.fh[i] += dt * qc;
    }
    else
    {
        // m c dT/dt = Q + hS (T_f - T): exact for the linear convective relaxation, Q frozen.
        const double ic = A.ic[i];
        const double gr = A.hS[i] * ic;
        const double dT = A.hw[i] * (A.Q[i] * ic + gr * (A.TF[i] - A.T[i]));
        A.T[i] += dT;
        A.fh[i] += dT / ic - dt * A.Q[i];
    }
}

// Drift of particle i and the start of this step's sums; returns whether it moved more than
// half the skin from xb (xb nullptr: false).
__attribute__((always_inline)) inline bool drift(const Arrays& A, std::size_t i, double dt,
                                                 const double* __restrict xb, double halfSkin2)
{
    double d2 = 0;
    for (int c = 0; c < 3; ++c)
    {
        const std::size_t q = 3 * i + c;
        A.x[q] += dt * A.v[q];
        if (xb) { const double d = A.x[q] - xb[q]; d2 += d * d; }
        A.f[q] = A.fe[q];
        A.tq[q] = 0;
    }
    A.Q[i] = A.qe[i];
    return d2 > halfSkin2;
}

template<bool Exponential>
void kickHeatSweep(const Arrays& A, std::size_t n, double h, double dt, const double* g)
{
#pragma omp simd
    for (std::size_t i = 0; i < n; ++i)
    {
        kick(A, i, h, g);
        heat<Exponential>(A, i, dt);
    }
}

template<bool Exponential>
bool kickHeatKickDriftSweep(const Arrays& A, std::size_t n, double h, double dt, const double* g,
                            const double* xb, double halfSkin2)
{
    int moved = 0;
#pragma omp simd reduction(|:moved)
    for (std::size_t i = 0; i < n; ++i)
    {
        kick(A, i, h, g);                   // end of this step
        heat<Exponential>(A, i, dt);
        kick(A, i, h, g);                   // start of the next
        moved |= drift(A, i, dt, xb, halfSkin2);
    }
    return moved;
}

} // namespace

void refreshWeights(const Particles& p, double dt, TemperatureIntegrator integrator,
                    RelaxWeights& w)
{
    const double h = 0.5 * dt;
    const std::size_t n = p.nOwned;
    prepare(w, n, h, dt);
    const bool exponential = integrator == TemperatureIntegrator::exponential;
    for (std::size_t i = 0; i < n; ++i)
    {
        // h phi(k h) and dt phi(g dt), from the store when the rate is the one they came from
        const double k = p.beta[i] * p.invMass[i];
        if (w.k[i] != k) { w.k[i] = k; w.kickW[i] = h * relaxWeight(k * h); }
        if (!exponential) continue;
        const double g = p.hS[i] * p.invHeatCapacity[i];
        if (w.g[i] != g) { w.g[i] = g; w.heatW[i] = dt * relaxWeight(g * dt); }
    }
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
    const double h = 0.5 * dt;
    const double g[3] = {gravity.x, gravity.y, gravity.z};
    const Arrays A(p, w);
    const double* xb = xBuild ? &xBuild->x : nullptr;
    int moved = xBuild == nullptr;
    const std::size_t n = p.nOwned;
#pragma omp simd reduction(|:moved)
    for (std::size_t i = 0; i < n; ++i)
    {
        kick(A, i, h, g);
        moved |= drift(A, i, dt, xb, halfSkin2);      // the old forces are used up
    }
    return moved;
}

void kickHeat(Particles& p, double dt, const Vec3& gravity, TemperatureIntegrator integrator,
              const RelaxWeights& w)
{
    const double g[3] = {gravity.x, gravity.y, gravity.z};
    const Arrays A(p, w);
    if (integrator == TemperatureIntegrator::exponential)
        kickHeatSweep<true>(A, p.nOwned, 0.5 * dt, dt, g);
    else
        kickHeatSweep<false>(A, p.nOwned, 0.5 * dt, dt, g);
}

bool kickHeatKickDrift(Particles& p, double dt, const Vec3& gravity,
                       TemperatureIntegrator integrator, const Vec3* xBuild, double halfSkin2,
                       const RelaxWeights& w)
{
    const double g[3] = {gravity.x, gravity.y, gravity.z};
    const Arrays A(p, w);
    const double* xb = xBuild ? &xBuild->x : nullptr;
    const bool moved = integrator == TemperatureIntegrator::exponential
        ? kickHeatKickDriftSweep<true>(A, p.nOwned, 0.5 * dt, dt, g, xb, halfSkin2)
        : kickHeatKickDriftSweep<false>(A, p.nOwned, 0.5 * dt, dt, g, xb, halfSkin2);
    return moved || xBuild == nullptr;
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
