// The fluid's response to a cell's collective motion (dem/collectiveResponse.hpp), against the
// analytic relaxation of a cell whose particles move together, and its DEM-step bound.
#include "impact.hpp"

#include "thermalDEM/dem/collectiveResponse.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace thermalDEM;
using namespace thermalDEM::test;

namespace {

const double R = 5e-4, U = 0.01;

// Three spheres far apart (no contacts, no gravity), at rest, drag coefficient beta towards
// uFluid (0, 0, U) with m/beta = tau. Particles 0 and 1 share cell 0, particle 2 is alone in
// cell 1; all have fluid fraction alpha (r = (1 - alpha)/alpha). Initialised, response begun.
System cell(double dt, double tau, double alpha, bool response)
{
    MaterialTable mats;
    mats.add(material("glass", 1e7, 0.3, 2500));
    DEMSettings s = quietSettings(dt);
    s.conduction = false;
    s.allowUnstableTimeStep = true;     // the contact limits do not matter: nothing touches
    System sys(mats, s);
    for (int k = 0; k < 3; ++k)
    {
        ParticleInit p;
        p.radius = R;
        p.x = {k * 10 * R, 0, 0};
        sys.addParticle(p);
    }
    sys.initialise();
    const System::CouplingFields c = sys.coupling();
    for (std::size_t i = 0; i < c.n; ++i)
    {
        c.beta[i] = sys.view().mass[i] / tau;
        c.uFluid[i] = {0, 0, U};
    }
    if (response)
    {
        const double r = (1 - alpha) / alpha;
        sys.beginCollectiveResponse({0, 0, 1}, {r, r, r});
    }
    return sys;
}

} // namespace

// A cell moving together from rest: the drag towards U - r v and the pressure part
// -beta r (1 + r) v add to dv/dt = (U - v/alpha^2)/tau, so v = alpha^2 U (1 - exp(-t/(alpha^2
// tau))): alpha^2 times the speed and 1/alpha^2 times the rate of a lone particle. The response
// is applied after each drift, one DEM step late: error of order dt/(alpha^2 tau) = 4e-3 here;
// bound 1 %.
TEST(CollectiveResponse, cellRelaxesAsTheAnalyticCollectiveMode)
{
    const double tau = 1e-3, alpha = 0.5, dt = 1e-6;
    System sys = cell(dt, tau, alpha, true);
    const long n = 1000;              // t = 1 ms = 4 alpha^2 tau
    sys.run(n);
    const double t = n * dt;
    const double expected = alpha * alpha * U * (1 - std::exp(-t / (alpha * alpha * tau)));
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(sys.view().v[i].z, expected, 1e-2 * expected) << "particle " << i;
    // a lone particle without the response relaxes to U at the rate 1/tau
    System lone = cell(dt, tau, alpha, false);
    lone.run(n);
    EXPECT_NEAR(lone.view().v[0].z, U * (1 - std::exp(-t / tau)), 1e-6 * U);
}

// Only the cell mean counts: a particle moving against its cell-mate keeps the drag of a lone
// particle for the difference (the mean stays at rest, so nothing responds).
TEST(CollectiveResponse, relativeMotionInACellIsNotDamped)
{
    const double tau = 1e-3, alpha = 0.5, dt = 1e-6;
    System sys = cell(dt, tau, alpha, true);
    const System::CouplingFields c = sys.coupling();
    c.uFluid[0] = {0, 0, U};
    c.uFluid[1] = {0, 0, -U};
    sys.beginCollectiveResponse({0, 0, 1}, {1, 1, 1});
    sys.run(500);
    const double expected = U * (1 - std::exp(-500 * dt / tau));
    EXPECT_NEAR(sys.view().v[0].z, expected, 1e-6 * U);
    EXPECT_NEAR(sys.view().v[1].z, -expected, 1e-6 * U);
}

// The bound on the DEM step: the response is explicit over a DEM step, so a cell's deviation
// from its steady speed is amplified per step by e - (1 - e)(1/alpha^2 - 1), e = exp(-dt/tau),
// and grows above dt = -tau ln(1 - 2 alpha^2) (frozenResponseLimit). Measured on the System:
// decays at 0.8 x the bound, grows at 1.25 x.
TEST(CollectiveResponse, demStepBoundSeparatesDecayFromGrowth)
{
    const double tau = 1e-3, alpha = 0.3;
    const double limit = frozenResponseLimit(tau, alpha);
    EXPECT_NEAR(limit, -tau * std::log(1 - 2 * alpha * alpha), 1e-15);
    const double vInf = alpha * alpha * U;
    for (double f : {0.8, 1.25})
    {
        System sys = cell(f * limit, tau, alpha, true);
        EXPECT_NEAR(sys.collectiveStableStep(), limit, 1e-12 * limit);
        sys.run(5);
        const double d5 = std::abs(sys.view().v[0].z - vInf);
        sys.run(40);
        const double d45 = std::abs(sys.view().v[0].z - vInf);
        if (f < 1)
            EXPECT_LT(d45, 0.1 * d5) << "at " << f << " x the bound";
        else
            EXPECT_GT(d45, 10 * d5) << "at " << f << " x the bound";
    }
    // no bound where the fluid fraction is 1/sqrt(2) or more
    EXPECT_TRUE(std::isinf(frozenResponseLimit(tau, 0.71)));
}
