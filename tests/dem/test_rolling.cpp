// EPSD rolling resistance: a rolling sphere decelerates at the rate the rolling torque
// mu_r R F_n gives, and comes to rest without oscillating.
#include "impact.hpp"

#include <gtest/gtest.h>

using namespace thermalDEM;
using namespace thermalDEM::test;

namespace {
System roller(double muRoll, bool rollingOn)
{
    MaterialTable mats;
    Material m = material("steel", 1e8, 0.3, 7800, 0.5, 0.5);
    m.muRoll = muRoll;
    mats.add(m);
    DEMSettings s = quietSettings(2e-6);
    s.gravity = {0, 0, -9.81};
    s.rollingFriction = rollingOn;
    System sys(mats, s);
    ParticleInit p;
    const double R = 1e-3;
    p.radius = R;
    // resting at its static overlap on the floor, rolling without slip at 0.05 m/s
    const double m0 = 7800 * 4.0 / 3.0 * M_PI * R * R * R;
    const double Es = effectiveModulus(1e8, 0.3, 1e8, 0.3);
    const double d = std::pow(3 * m0 * 9.81 / (4 * Es * std::sqrt(R)), 2.0 / 3.0);
    p.x = {0, 0, R - d};
    p.v = {0.05, 0, 0};
    p.omega = {0, 0.05 / R, 0};
    sys.addParticle(p);
    PlaneWall w;
    w.name = "floor";
    sys.addWall(w);
    sys.initialise();
    return sys;
}
}

TEST(Rolling, decelerationOfARollingSphere)
{
    const double muR = 0.05;
    System sys = roller(muR, true);
    // The freshly made contact spins at 50 rad/s while its rolling spring builds up (~20
    // steps): the EPSD dashpot takes an impulse then. The steady deceleration is measured
    // after that, between 4 and 20 ms (the sphere stops after ~0.14 s).
    sys.run(2000);
    const double v0 = sys.view().v[0].x;
    sys.run(8000);
    const double a = (sys.view().v[0].x - v0) / 0.016;
    // rolling without slip: (m + I/R^2) dv/dt = -mu_r R* F_n / R, F_n = m g, R* = R
    // -> dv/dt = -(5/7) mu_r g. 1e-3: the spring is fully mobilised, the contact sits at its
    // static overlap (measured agreement 1e-5)
    EXPECT_NEAR(a / (-5.0 / 7.0 * muR * 9.81), 1, 1e-3);
}

TEST(Rolling, comesToRestWithoutOscillating)
{
    System sys = roller(0.05, true);
    sys.run(100000);                     // 0.2 s: stopped at ~0.14 s
    double maxW = 0;
    for (int k = 0; k < 200; ++k)
    {
        sys.run(50);
        maxW = std::max(maxW, std::abs(sys.view().omega[0].y));
    }
    // at rest: angular speed below 1e-3 of the initial 50 rad/s (no rocking about the contact)
    EXPECT_LT(maxW, 1e-3 * 50);
    EXPECT_LT(std::abs(sys.view().v[0].x), 1e-3 * 0.05);
}

TEST(Rolling, switchedOffKeepsRolling)
{
    System sys = roller(0.05, false);
    sys.run(10000);
    // no rolling resistance: rolling without slip is a free motion (1e-4: the sphere sits
    // in a slightly bouncing Hertz contact, tangential damping only)
    EXPECT_NEAR(sys.view().v[0].x / 0.05, 1, 1e-4);
}
