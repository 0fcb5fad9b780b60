// Conservation: energy of an elastic gas in a box, momentum without walls, heat with conduction.
#include "gas.hpp"

#include <gtest/gtest.h>

using namespace thermalDEM;
using namespace thermalDEM::test;

namespace {
double totalEnergy(const System& s)
{
    const auto e = s.energy();
    return e.kinetic + e.rotational + e.gravity + e.elastic;
}
}

// Elastic (e = 1, mu = 0), no gravity, a gas in a box: the 1,000 particles for 1e5 steps,
// dt = t_c/50 at the largest relative speed.
TEST(Conservation, elasticGasEnergyDrift)
{
    MaterialTable mats;
    mats.add(material("elastic", 1e7, 0.3, 2500, 1.0, 0.0));
    GasSetup g;
    g.nx = g.ny = g.nz = 10;
    g.speed = 0.5;
    const double m = 2500 * 4.0 / 3.0 * M_PI * std::pow(g.R, 3);
    const double Es = effectiveModulus(1e7, 0.3, 1e7, 0.3);
    const double tc = hertzContactDuration(0.5 * m, Es, 0.5 * g.R, 2 * std::sqrt(3.0) * g.speed);
    DEMSettings s = quietSettings(tc / 50);
    System sys(mats, s);
    std::mt19937 rng(7);
    fillGas(sys, g, rng);
    sys.initialise();
    const double E0 = totalEnergy(sys);
    long contactsSeen = 0;
    double worst = 0;
    for (int k = 0; k < 100000; ++k)
    {
        sys.step();
        if (k % 100 == 0)
        {
            contactsSeen += sys.neighbours().touching();
            worst = std::max(worst, std::abs(totalEnergy(sys) - E0) / E0);
        }
    }
    EXPECT_GT(contactsSeen, 1000);     // the gas did collide (not a free-flight test)
    // the bound: relative drift of the total (kinetic + elastic) energy below 1e-4
    EXPECT_LT(std::abs(totalEnergy(sys) - E0) / E0, 1e-4);
    EXPECT_LT(worst, 1e-4);            // and at every sampled instant
}

// Damped, frictional, spinning, polydisperse cluster without walls or gravity: the contact
// forces are equal and opposite, so the total momentum is conserved to round-off.
TEST(Conservation, momentumWithoutWalls)
{
    MaterialTable mats;
    Material m = material("sticky", 1e7, 0.3, 2500, 0.5, 0.5);
    m.muRoll = 0.1;
    mats.add(m);
    GasSetup g;
    g.box = false;
    g.spacing = 2.1e-3;
    g.spin = 50;
    g.polydispersity = 0.02;
    g.speed = 0.3;
    System sys(mats, quietSettings(2e-6));
    std::mt19937 rng(3);
    fillGas(sys, g, rng);
    sys.initialise();
    auto momentum = [&]()
    {
        Vec3 P;
        const auto& p = sys.view();
        for (std::size_t i = 0; i < p.nOwned; ++i) P += p.mass[i] * p.v[i];
        return P;
    };
    const Vec3 P0 = momentum();
    double scale = 0;
    for (std::size_t i = 0; i < sys.view().nOwned; ++i)
        scale += sys.view().mass[i] * norm(sys.view().v[i]);
    sys.run(5000);
    EXPECT_GT(sys.energy().dissipated, 0);     // contacts happened and dissipated
    // round-off: 125 particles x 5000 steps of sums of O(scale) terms, far below 1e-12 scale
    EXPECT_NEAR(norm(momentum() - P0) / scale, 0, 1e-12);
}

// Conduction only (adiabatic walls, no fluid): sum m c T is constant to round-off, while
// the particles move, collide and exchange heat.
TEST(Conservation, heatWithConductionOnly)
{
    MaterialTable mats;
    Material m = material("conductor", 1e7, 0.3, 2500, 0.7, 0.3);
    m.lambda = 200;
    m.cp = 900;
    mats.add(m);
    GasSetup g;
    g.spacing = 2.2e-3;
    g.speed = 0.3;
    DEMSettings s = quietSettings(2e-6);
    s.gravity = {0, 0, -9.81};
    System sys(mats, s);
    std::mt19937 rng(5);
    fillGas(sys, g, rng);
    sys.initialise();
    const double H0 = sys.energy().heat;
    double Tmin0 = 1e9, Tmax0 = 0;
    for (double T : sys.view().T) { Tmin0 = std::min(Tmin0, T); Tmax0 = std::max(Tmax0, T); }
    sys.run(20000);
    double spread = 0;
    for (double T : sys.view().T) spread = std::max(spread, T);
    EXPECT_LT(spread, Tmax0 - 1e-3);            // heat did flow (hottest particle cooled)
    // round-off: each step adds sum(dt Q_i) with Q_i pairwise antisymmetric; 1e-13 relative
    // allows 2e4 steps x 125 particles of 1e-16 errors
    EXPECT_NEAR((sys.energy().heat - H0) / H0, 0, 1e-12);
}
