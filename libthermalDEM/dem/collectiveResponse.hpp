// The fluid's response, within one coupling step, to the particles of a cell moving together.
//
// A fluid solve fixes the fluid velocity u_f and the pressure-gradient force at the particles
// for the DEM steps that follow it. When the particles of a dense cell (fluid fraction alpha)
// change their mass-weighted mean velocity by dv, the fluid answers at once: with the mixture
// flux j = alpha u + (1 - alpha) v through the cell held and the fluid's inertia neglected
// against the drag,
//     du_f            = -r dv,              r = (1 - alpha)/alpha      (continuity)
//     -V_p d(grad p)  = -beta r (1 + r) dv                             (fluid momentum,
//                                             alpha grad p = K (v - u) + ..., K V_p = (1-alpha) beta)
// so the fluid force on each particle of the cell changes by -beta (1/alpha^2 - 1) dv.
// Frozen over the coupling step dt, that part is explicit and the cell's collective velocity
// is amplified by g = e - (1 - e)(1/alpha^2 - 1) per step, e = exp(-beta dt/m): it overshoots
// for e < 1 - alpha^2 and grows for e < 1 - 2 alpha^2 (alpha < 1/sqrt 2), e.g. at alpha 0.4
// for dt > 0.39 m/beta (docs/notes/2026-12-15-coupling-runaway.md).
//
// This class applies the response at every DEM step instead: u_f and the force follow the
// cell's mean velocity, so it is explicit only over the DEM step, with the same bound there:
//     dt_DEM < -(m/beta) ln(1 - 2 alpha^2)                       (stableStep()).
// The drag part (du_f) reaches the fluid through the particles' drag impulse; the pressure
// part is the fluid's own pressure, which its next solve recomputes.
#pragma once

#include "thermalDEM/common/vec3.hpp"
#include "thermalDEM/dem/particles.hpp"

#include <vector>

namespace thermalDEM {

// The coupling step at which a cell's collective mode grows when the fluid's response is
// frozen over it: |g| = 1, e = 1 - 2 alpha^2, dt = -tau ln(1 - 2 alpha^2); infinite for
// alpha >= 1/sqrt(2). tau = m/beta [s], alpha the particle's fluid fraction [-]. [s]
double frozenResponseLimit(double tau, double alpha);

class CollectiveResponse
{
public:
    // Start a coupling step: group[i] >= 0 is the cell of owned particle i (-1: no response),
    // r[i] = (1 - alpha_i)/alpha_i >= 0 its displacement ratio. The cells' mean velocities and
    // the particles' uFluid now are the reference. Throws InputError on sizes or values.
    void begin(const Particles& p, std::vector<long> group, std::vector<double> r);
    // End the response (a System starts without one; the solver begins one per CFD step).
    void end() { group_.clear(); }
    bool active() const { return !group_.empty(); }

    // After a drift: uFluid of every owned particle in a group from its cell's mean velocity
    // change, and the pressure part added to f.
    void apply(Particles& p);

    // Smallest frozenResponseLimit(m/beta, alpha) over the owned particles with a response,
    // the bound on the DEM step [s] (infinite without).
    double stableStep(const Particles& p) const;

private:
    std::vector<long> group_;
    std::vector<double> r_;
    std::vector<Vec3> u0_;          // uFluid at begin()
    std::vector<Vec3> mean0_;       // cell mean velocity at begin()
    std::vector<Vec3> mean_;        // work arrays per cell
    std::vector<Vec3> momentum_;
    std::vector<double> invMass_;   // 1 / particle mass of each cell, from begin()

    void means(const Particles& p, std::vector<Vec3>& mean);
};

} // namespace thermalDEM
