// Test helper: particles on a jittered lattice with random velocities, optionally in a box.
#pragma once

#include "impact.hpp"

#include <random>

namespace thermalDEM::test {

struct GasSetup
{
    int nx = 5, ny = 5, nz = 5;     // lattice
    double R = 1e-3;                // radius [m]
    double spacing = 3e-3;          // lattice spacing [m]
    double speed = 0.5;             // velocity components uniform in [-speed, speed] [m/s]
    double spin = 0;                // angular velocity components in [-spin, spin] [rad/s]
    double polydispersity = 0;      // radii uniform in R (1 +- polydispersity)
    bool box = true;                // six planes around the lattice
    unsigned seed = 1;
};

inline void fillGas(System& sys, const GasSetup& g, std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < g.nx; ++i)
        for (int j = 0; j < g.ny; ++j)
            for (int k = 0; k < g.nz; ++k)
            {
                ParticleInit p;
                p.radius = g.R * (1 + g.polydispersity * u(rng));
                const double jit = 0.1 * (g.spacing - 2 * g.R * (1 + g.polydispersity));
                p.x = {(i + 0.5) * g.spacing + jit * u(rng), (j + 0.5) * g.spacing + jit * u(rng),
                       (k + 0.5) * g.spacing + jit * u(rng)};
                p.v = {g.speed * u(rng), g.speed * u(rng), g.speed * u(rng)};
                p.omega = {g.spin * u(rng), g.spin * u(rng), g.spin * u(rng)};
                p.T = 300 + 100 * (0.5 + 0.5 * u(rng));
                sys.addParticle(p);
            }
    if (!g.box) return;
    const Vec3 L{g.nx * g.spacing, g.ny * g.spacing, g.nz * g.spacing};
    const Vec3 n[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const Vec3 o[6] = {{0, 0, 0}, {L.x, 0, 0}, {0, 0, 0}, {0, L.y, 0}, {0, 0, 0}, {0, 0, L.z}};
    for (int w = 0; w < 6; ++w)
    {
        PlaneWall pw;
        pw.name = "box" + std::to_string(w);
        pw.point = o[w];
        pw.normal = n[w];
        sys.addWall(pw);
    }
}

} // namespace thermalDEM::test
