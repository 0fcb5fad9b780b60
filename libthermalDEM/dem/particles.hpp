// Particle storage: structure of arrays, one std::vector per field, index i = one particle.
//
// Owned particles come first, [0, nOwned); ghosts (copies of other ranks' particles, positions
// and velocities set by the caller, never integrated here) follow, [nOwned, size()).
// The index of a particle may change when System::sortSpatially() or migration reorders the
// arrays; gid (the global id) never changes and is what contact history is keyed by.
//
// Fluid coupling (all per particle, set by the caller between steps, kept until changed):
//   fExt   [N]     external force added every step (e.g. pressure gradient, buoyancy, lift)
//   qExt   [W]     external heat rate added every step
//   beta   [kg/s]  implicit drag coefficient: drag F_d = beta (uFluid - v), integrated
//                  exponentially so that any beta dt / m is stable
//   uFluid [m/s]   fluid velocity seen by the particle
//   hS     [W/K]   convective conductance h S: Q_conv = hS (TFluid - T), exponential in the
//                  "exponential" temperature integrator
//   TFluid [K]     fluid temperature seen by the particle
// Read back (accumulated over steps until System::resetExchange()):
//   fluidImpulse [N s]  momentum the particle received from beta (uFluid - v)
//   fluidHeat    [J]    heat the particle received from hS (TFluid - T)
// so the fluid can lose exactly what the particles gained.
#pragma once

#include "thermalDEM/common/vec3.hpp"

#include <cstdint>
#include <vector>

namespace thermalDEM {

// One particle as given by the caller.
struct ParticleInit
{
    std::int64_t gid = -1;      // global id; -1: System assigns the next free one
    Vec3 x, v, omega;
    double radius = 0;          // [m]
    double T = 293.15;          // [K]
    int material = 0;
    int kind = 0;               // the caller's label (e.g. a particle kind); never read here
};

struct Particles
{
    // State
    std::vector<Vec3> x, v, omega;
    std::vector<double> T;              // temperature [K]
    // Per-step results of the force/heat pass (contacts + fExt/qExt, no gravity, no drag)
    std::vector<Vec3> f, torque;        // [N], [N m]
    std::vector<double> Q;              // heat rate [W]
    // Constant per particle
    std::vector<double> radius, mass;   // [m], [kg]
    std::vector<double> invMass, invInertia, invHeatCapacity;   // 1/m, 1/I, 1/(m c_p)
    std::vector<int> material;
    std::vector<int> kind;              // the caller's label, carried along (ParticleInit::kind)
    std::vector<std::int64_t> gid;
    // Coupling hooks (see above)
    std::vector<Vec3> fExt, uFluid, fluidImpulse;
    std::vector<double> qExt, beta, hS, TFluid, fluidHeat;

    std::size_t nOwned = 0;

    std::size_t size() const { return x.size(); }
    std::size_t nGhost() const { return x.size() - nOwned; }

    // Append one particle with derived mass properties from the material density/heat capacity
    // (a radius, rho or cp that is not finite and > 0 throws InputError before any division).
    // Owned particles must be added before ghosts (ghost = true appends after them).
    void add(const ParticleInit& p, double rho, double cp, bool ghost = false);

    // Reorder: new index k holds the particle that was at order[k] (order may be shorter than
    // size(): the particles not in it are dropped).
    void permute(const std::vector<std::size_t>& order);

    // Remove particle i (swap with the last of its kind and pop).
    void remove(std::size_t i);

    void resize(std::size_t n);
};

} // namespace thermalDEM
