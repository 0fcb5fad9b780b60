// Fluid-coupling hooks: implicit drag, convective exchange, external force and heat, and the
// read-back of what was exchanged.
#include "gas.hpp"

#include <gtest/gtest.h>

using namespace thermalDEM;
using namespace thermalDEM::test;

namespace {
System single(double dt, const Vec3& g)
{
    MaterialTable mats;
    mats.add(material("m", 1e7, 0.3, 2500, 0.5, 0.3));
    DEMSettings s = quietSettings(dt);
    s.gravity = g;
    System sys(mats, s);
    ParticleInit p;
    p.radius = 1e-3;
    p.v = {0, 0, 0};
    sys.addParticle(p);
    return sys;
}
}

// Drag F = beta (u_f - v) is integrated exactly: the velocity follows
// v = u_f + (v0 - u_f) exp(-beta t/m) at any beta dt/m, here 0.5 and 1e3.
TEST(Coupling, implicitDragIsExactAndStable)
{
    for (double stiffness : {0.5, 1e3})
    {
        System sys = single(1e-5, {0, 0, 0});
        const auto& p = sys.view();
        const double m = p.mass[0], beta = stiffness * m / 1e-5;
        const System::CouplingFields c = sys.coupling();
        c.beta[0] = beta;
        c.uFluid[0] = {0.2, 0, -0.1};
        sys.initialise();
        sys.run(50);
        const double f = std::exp(-beta * 50e-5 / m);
        // round-off: the exponential update is the exact solution of dv/dt = k (u - v)
        EXPECT_NEAR(p.v[0].x, 0.2 * (1 - f), 1e-12) << "beta dt/m = " << stiffness;
        EXPECT_NEAR(p.v[0].z, -0.1 * (1 - f), 1e-12) << "beta dt/m = " << stiffness;
        // what the fluid gave is what the particle gained (no other force): m v
        EXPECT_NEAR(p.fluidImpulse[0].x / (m * p.v[0].x), 1, 1e-12);
    }
}

// With gravity the particle reaches its terminal velocity u_f + m g / beta.
TEST(Coupling, terminalVelocityWithGravity)
{
    System sys = single(1e-5, {0, 0, -9.81});
    const auto& p = sys.view();
    const double m = p.mass[0], beta = 20 * m / 1e-5;    // relaxation time 5e-7 s << dt
    sys.coupling().beta[0] = beta;
    sys.initialise();
    sys.run(10);
    // exact relaxation over 10 steps of 20 relaxation times: converged to round-off
    EXPECT_NEAR(p.v[0].z, -9.81 * m / beta, 1e-12);
}

// Colliding, dragged, heated particles: the total momentum change is gravity plus what the
// fluid gave (contacts cancel), and the heat change is what the fluid gave (conduction
// cancels), so the fluid can lose exactly what the particles gained.
TEST(Coupling, exchangedMomentumAndHeatBalance)
{
    MaterialTable mats;
    Material m = material("m", 1e7, 0.3, 2500, 0.6, 0.4);
    m.lambda = 100;
    mats.add(m);
    GasSetup g;
    g.box = false;
    g.spacing = 2.1e-3;
    g.speed = 0.2;
    DEMSettings s = quietSettings(2e-6);
    s.gravity = {0, 0, -9.81};
    s.temperatureIntegrator = "exponential";
    System sys(mats, s);
    std::mt19937 rng(9);
    fillGas(sys, g, rng);
    const auto& p = sys.view();
    const System::CouplingFields c = sys.coupling();
    for (std::size_t i = 0; i < c.n; ++i)
    {
        c.beta[i] = 1e3 * p.mass[i];
        c.uFluid[i] = {0.1, 0, 0.3};
        c.hS[i] = 1e-3;
        c.TFluid[i] = 350;
    }
    sys.initialise();
    Vec3 P0;
    double H0 = 0, M = 0;
    for (std::size_t i = 0; i < p.nOwned; ++i) { P0 += p.mass[i] * p.v[i]; M += p.mass[i]; }
    H0 = sys.energy().heat;
    const long n = 2000;
    sys.run(n);
    Vec3 P1, J;
    double Qf = 0;
    for (std::size_t i = 0; i < p.nOwned; ++i)
    {
        P1 += p.mass[i] * p.v[i];
        J += p.fluidImpulse[i];
        Qf += p.fluidHeat[i];
    }
    const Vec3 grav = (M * n * 2e-6) * s.gravity;
    EXPECT_GT(sys.energy().dissipated, 0);     // there were contacts
    // round-off in sums of 125 particles over 2000 steps
    EXPECT_NEAR(norm(P1 - P0 - J - grav) / norm(J), 0, 1e-10);
    EXPECT_NEAR((sys.energy().heat - H0) / Qf, 1, 1e-9);
    sys.resetExchange();
    EXPECT_EQ(p.fluidHeat[0], 0);
}

// Caller-given force and heat rate per particle.
TEST(Coupling, externalForceAndHeat)
{
    System sys = single(1e-5, {0, 0, 0});
    const auto& p = sys.view();
    const double m = p.mass[0], c = 1000;
    const System::CouplingFields hooks = sys.coupling();
    hooks.fExt[0] = {m * 2.0, 0, 0};    // 2 m/s2
    hooks.qExt[0] = 0.5;                // W
    sys.initialise();
    sys.run(1000);
    // constant force and heat: velocity Verlet and Euler are exact for these (round-off)
    EXPECT_NEAR(p.v[0].x, 2.0 * 1e-2, 1e-12);
    EXPECT_NEAR(p.x[0].x, 0.5 * 2.0 * 1e-4, 1e-12);
    EXPECT_NEAR(p.T[0] - 293.15, 0.5 * 1e-2 / (m * c), 1e-9);
}
