// Settling: particles poured into a box come to rest, none leaves it.
#include "gas.hpp"

#include <gtest/gtest.h>

using namespace thermalDEM;
using namespace thermalDEM::test;

TEST(Settling, pouredParticlesComeToRestInsideTheBox)
{
    MaterialTable mats;
    Material m = material("glass", 5e6, 0.3, 2500, 0.3, 0.5);
    m.muRoll = 0.05;        // EPSD rolling resistance: lets a heap come to rest
    mats.add(m);
    GasSetup g;
    g.nx = g.ny = 6;
    g.nz = 8;
    g.spacing = 2.4e-3;
    g.speed = 0.1;
    g.polydispersity = 0.1;
    g.box = true;
    DEMSettings s = quietSettings(1e-5);
    s.gravity = {0, 0, -9.81};
    System sys(mats, s);
    std::mt19937 rng(11);
    fillGas(sys, g, rng);
    sys.initialise();
    double peak = 0, ke = 0;
    for (int k = 0; k < 60000; ++k)
    {
        sys.step();
        const auto e = sys.energy();
        ke = e.kinetic + e.rotational;
        peak = std::max(peak, ke);
        if (k > 1000 && ke < 1e-7 * peak) break;
    }
    // the criterion: kinetic energy falls by a factor 1e6 from its peak
    EXPECT_LT(ke, 1e-6 * peak);
    const auto& p = sys.view();
    for (std::size_t i = 0; i < p.nOwned; ++i)
    {
        for (const auto& w : sys.planes())
        {
            // no particle outside the walls: centre on the inner side, overlap below 5 % of R
            // (static load of a few particles on a soft 5 MPa material)
            EXPECT_GT(signedDistance(w, p.x[i]), 0.95 * p.radius[i]) << "particle " << p.gid[i];
        }
    }
}
