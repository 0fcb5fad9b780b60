// The advisor's contact limit keeps its restitution promise: at every step up to
// t_c / restitutionContactSteps(e) a head-on Hertz-Tsuji impact realises |e_real - e| <= 1e-3
// (the library's restitution tolerance), pair and wall, worst of 8 phases of the first touch.
// And it is not needlessly small: for damped contacts the error passes 1e-3 below twice the
// limit (measured first failures: tutorials/stabilityMap/README.md).
#include "experiments.hpp"

#include <gtest/gtest.h>

using namespace thermalDEM;
using namespace thermalDEM::stability;

namespace {

// First failure of the restitution promise, dt / the advisor's contact limit, scanned from an
// eighth of the limit up on a 2^(1/8) grid (the error is not monotone in dt) and bisected.
double restitutionFailure(const ContactCase& c)
{
    const StabilityReport r = contactReport(c);
    const double lim = r.contactDuration / r.contactSteps;
    return failureRatio([&](double q) { return !restitutionWorst(c, q * lim).stable; }, 0.125,
                        16, 8, 1e-3);
}

ContactCase impact(double e, bool wall)
{
    ContactCase c;
    c.e = e;
    c.wall = wall;
    c.name = wall ? "wall" : "pair";
    return c;
}

} // namespace

// e = 1, 0.9, 0.5, pair and wall: no step up to the limit breaks the promise; for e < 1 a
// step of twice the limit does (factor 1.1 of margin in the count, so the failure lies at
// 1.0 .. 2 x the limit).
TEST(RestitutionLimit, heldUpToTheLimitPairAndWall)
{
    for (double e : {1.0, 0.9, 0.5})
        for (bool wall : {false, true})
        {
            const ContactCase c = impact(e, wall);
            const StabilityReport r = contactReport(c);
            ASSERT_EQ(r.bound, "contact") << c.name << " e " << e;
            EXPECT_DOUBLE_EQ(r.contactSteps, restitutionContactSteps(e));
            const double f = restitutionFailure(c);
            EXPECT_GT(f, 1.0) << c.name << " e " << e << ": fails at " << f << " x the limit";
            if (e < 1) EXPECT_LT(f, 2.0) << c.name << " e " << e;
        }
}

// Between the measured nodes the interpolated count holds too.
TEST(RestitutionLimit, heldBetweenTheNodes)
{
    for (double e : {0.98, 0.96, 0.93, 0.85, 0.75, 0.65, 0.55, 0.45, 0.35, 0.25, 0.15, 0.05})
        for (bool wall : {false, true})
        {
            const ContactCase c = impact(e, wall);
            EXPECT_GT(restitutionFailure(c), 1.0) << c.name << " e " << e;
        }
}

// The count: at least 20 (the elastic contact's energy), growing as e falls, and a fixed
// contactSteps in the settings overrides it.
TEST(RestitutionLimit, stepCount)
{
    EXPECT_DOUBLE_EQ(restitutionContactSteps(1.0), 20);
    EXPECT_GT(restitutionContactSteps(0.9), 33.7);      // measured first failure at t_c/33.7
    EXPECT_GT(restitutionContactSteps(0.5), 161.5);     // ... at t_c/161.5
    double last = 0;
    for (double e = 1.0; e > 0.01; e -= 0.01)
    {
        EXPECT_GE(restitutionContactSteps(e), last) << e;
        last = restitutionContactSteps(e);
    }
    EXPECT_THROW(restitutionContactSteps(0.0), InputError);
    EXPECT_THROW(restitutionContactSteps(1.1), InputError);
}
