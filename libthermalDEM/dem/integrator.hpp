// The integrator: velocity Verlet for translation and rotation (forces from the half-step
// velocity), the drag integrated exactly over each half kick, and the temperature advanced by
// the selected integrator. Models only compute forces and heat rates; this file moves things.
//
// One step of dt:
//   kickDrift:  v += dt/2 (f/m + g) and drag exactly; omega += dt/2 torque/I;  x += dt v;
//               then f = fExt, torque = 0, Q = qExt ready for this step's sums
//   (caller: neighbour check, ghost refresh, contact forces)
//   kickHeat:   v, omega as above;  T advanced by the temperature integrator
#pragma once

#include "thermalDEM/common/selector.hpp"
#include "thermalDEM/dem/particles.hpp"
#include "thermalDEM/common/vec3.hpp"

#include <vector>

namespace thermalDEM {

enum class TemperatureIntegrator { explicitEuler, exponential };

// "explicit" (seed eq. 14) or "exponential" (convective term exact, stable at any dt).
const Selector<TemperatureIntegrator>& temperatureIntegrators();

// phi(z) = (1 - exp(-z))/z, the exact-integration weight of a linear relaxation over one step;
// phi -> 1 for z -> 0 (explicit limit), phi ~ 1/z for z -> inf (relaxed state).
inline double relaxWeight(double z)
{
    return z < 1e-8 ? 1 - 0.5 * z : -std::expm1(-z) / z;
}

// The exact-integration weights of the owned particles, kept from step to step: the drag rate
// k = beta/m and the convective rate g = hS/(m c_p) are frozen over a coupling step, so the
// exponentials of a half kick, h phi(k h), and of a temperature step, dt phi(g dt), are the
// same for all its DEM steps. Each weight is stored with the rate and step it was computed
// from and recomputed when either differs (a new coupling step, a new dt, a reordering): the
// result is bit for bit that of computing it every step.
struct RelaxWeights
{
    std::vector<double> k, kickW, g, heatW;
    double h = 0, dt = 0;
    // no owned particle exchanges momentum with a fluid (every beta and fExt 0): the kicks
    // then read none of the fluid's arrays (a dry scene pays nothing for the coupling)
    bool dry = false;
};

// Bring the weights of the owned particles up to their present rates and this dt: before the
// sweeps below, after anything changed beta, hS, a mass or heat capacity, or the order.
void refreshWeights(const Particles& p, double dt, TemperatureIntegrator integrator,
                    RelaxWeights& w);

// The sweeps use the weights as they are (refreshWeights() with the same dt and integrator).
// First half kick and drift of the owned particles; returns true when one of them moved more
// than half the skin (squared distance > halfSkin2) from its position in xBuild (nullptr: no
// positions to compare with, returns true).
bool kickDrift(Particles& p, double dt, const Vec3& gravity, const Vec3* xBuild, double halfSkin2,
               const RelaxWeights& w);

// Second half kick and the temperature update of the owned particles.
void kickHeat(Particles& p, double dt, const Vec3& gravity, TemperatureIntegrator integrator,
              const RelaxWeights& w);

// kickHeat of one step and kickDrift of the next in one pass over the particles (the forces do
// not change in between): the same arithmetic per particle as the two calls, one sweep of the
// arrays instead of two. Returns kickDrift's skin check.
bool kickHeatKickDrift(Particles& p, double dt, const Vec3& gravity,
                       TemperatureIntegrator integrator, const Vec3* xBuild, double halfSkin2,
                       const RelaxWeights& w);

// A step of dt of the owned particles held in place (a frozen bed): nothing moves; the drag
// impulse they resist with, fluidImpulse = beta dt (uFluid - v) [N s], and the temperature
// from the external heat rate only, T += qExt dt / (m c_p) (explicit: qExt is the heat of a
// conductance already integrated exactly over dt, exchange/particleHeat.hpp).
void holdStep(Particles& p, double dt);

} // namespace thermalDEM
