#include "thermalDEM/dem/particles.hpp"

#include "thermalDEM/dem/inputValidation.hpp"

#include <algorithm>
#include <type_traits>

namespace thermalDEM {

namespace {
const double pi = 3.14159265358979323846;

// Apply f(vector) to every per-particle array, so that add/permute/remove cannot miss one.
template<class P, class F>
void forEachField(P& p, F f)
{
    f(p.x); f(p.v); f(p.omega); f(p.f); f(p.torque); f(p.fExt); f(p.uFluid); f(p.fluidImpulse);
    f(p.T); f(p.Q); f(p.radius); f(p.mass); f(p.invMass); f(p.invInertia); f(p.invHeatCapacity);
    f(p.qExt); f(p.beta); f(p.hS); f(p.TFluid); f(p.fluidHeat);
    f(p.material); f(p.kind); f(p.gid);
}
}

void Particles::resize(std::size_t n)
{
    forEachField(*this, [n](auto& a) { a.resize(n); });
    nOwned = std::min(nOwned, n);
}

void Particles::add(const ParticleInit& q, double rho, double cp, bool ghost)
{
    validateParticleInit(q, rho, cp);     // before dividing by the mass and heat capacity
    const std::size_t n = size();
    resize(n + 1);
    const double m = rho * 4.0 / 3.0 * pi * q.radius * q.radius * q.radius;
    x[n] = q.x;
    v[n] = q.v;
    omega[n] = q.omega;
    T[n] = q.T;
    TFluid[n] = q.T;
    radius[n] = q.radius;
    mass[n] = m;
    invMass[n] = 1 / m;
    invInertia[n] = 1 / (0.4 * m * q.radius * q.radius);    // solid sphere, seed eq. 6
    invHeatCapacity[n] = 1 / (m * cp);
    material[n] = q.material;
    kind[n] = q.kind;
    gid[n] = q.gid;
    if (!ghost)
    {
        // keep owned particles first: move the new one in front of the ghosts
        if (nOwned != n)
        {
            std::vector<std::size_t> order(n + 1);
            for (std::size_t k = 0; k <= n; ++k) order[k] = k;
            std::rotate(order.begin() + nOwned, order.begin() + n, order.end());
            permute(order);
        }
        ++nOwned;
    }
}

void Particles::permute(const std::vector<std::size_t>& order)
{
    forEachField(*this, [&order](auto& a)
    {
        std::remove_reference_t<decltype(a)> b(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) b[k] = a[order[k]];
        a.swap(b);
    });
}

void Particles::remove(std::size_t i)
{
    const std::size_t n = size();
    std::vector<std::size_t> order;
    order.reserve(n - 1);
    for (std::size_t k = 0; k < n; ++k) if (k != i) order.push_back(k);
    permute(order);
    if (i < nOwned) --nOwned;
}

} // namespace thermalDEM
