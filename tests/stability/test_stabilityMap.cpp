// The stability map's test (issue 6, "The stability map"; issue 3, "Stability"): for each
// method that can fail, the step at which it is observed to fail lies within a factor 2 of the
// limit the library's stability advisor predicts, and the stable method stays stable far beyond.
//
// Why a factor 2 and not closer: the advisor's limits are time scales (t_c/20, m c/(H + hS),
// m/beta), not exact stability boundaries, and the failure criterion of an impact (an energy
// error of 1e-3) is a choice; the issue asks that the prediction be right to within a factor 2
// in either direction, i.e. 0.5 <= observed / predicted <= 2. Where the boundary is known
// exactly (forward Euler, thermal) the test asserts the exact value instead, to the bisection's
// tolerance.
//
// Failure is found by scanning dt/limit on a grid of 2^(1/8) from below and bisecting (to a
// relative 1e-3) between the last stable grid point and the first failing one: the first
// failure seen from small steps up (an impact's energy error is not monotone in dt).
#include "experiments.hpp"

#include <gtest/gtest.h>

using namespace thermalDEM;
using namespace thermalDEM::stability;

namespace {

// The bisection's relative tolerance in failureRatio, and a margin for it on exact values.
const double bisectTol = 1e-3;
const double exactTol = 2 * bisectTol;

double contactFailure(const ContactCase& c)
{
    const double lim = contactReport(c).dtMechanical;
    return failureRatio([&](double q) { return !contactWorst(c, q * lim).stable; }, 0.25, 64, 8,
                        bisectTol);
}

void expectWithinFactor2(double observed, const char* what)
{
    EXPECT_GE(observed, 0.5) << what << ": observed failure / predicted limit = " << observed;
    EXPECT_LE(observed, 2.0) << what << ": observed failure / predicted limit = " << observed;
}

} // namespace

// Binary elastic impact at 1 m/s of two soft 2 mm spheres: the advisor's binding limit is the
// Hertz contact time / 20; failure = kinetic energy after the impact off by > 1e-3 (issue 3's
// tolerance), worst over 8 phases of the first touch within a step.
TEST(StabilityMap, contactPairFailsNearTheMechanicalLimit)
{
    ContactCase c;
    const StabilityReport r = contactReport(c);
    ASSERT_NE(r.limiting.find("Hertz"), std::string::npos) << r.limiting;
    const double f = contactFailure(c);
    RecordProperty("failureRatio", std::to_string(f));
    expectWithinFactor2(f, "pair impact");
    // half the limit: every phase conserves energy to 1e-3
    EXPECT_TRUE(contactWorst(c, 0.5 * r.dtMechanical).stable);
    // at 4x the error is an order of magnitude over the tolerance: the failure is real
    EXPECT_GT(contactWorst(c, 4 * r.dtMechanical).error, 10 * c.energyTolerance);
}

// The same on a plane wall of the same material (contact time from m* = m, R* = R).
TEST(StabilityMap, contactWallFailsNearTheMechanicalLimit)
{
    ContactCase c;
    c.name = "wall";
    c.wall = true;
    const StabilityReport r = contactReport(c);
    ASSERT_NE(r.limiting.find("Hertz"), std::string::npos) << r.limiting;
    const double f = contactFailure(c);
    RecordProperty("failureRatio", std::to_string(f));
    expectWithinFactor2(f, "wall impact");
    EXPECT_TRUE(contactWorst(c, 0.5 * r.dtMechanical).stable);
    EXPECT_GT(contactWorst(c, 4 * r.dtMechanical).error, 10 * c.energyTolerance);
}

// A slow impact (1 mm/s) where 0.3 t_Rayleigh binds instead of t_c/20: still within a factor
// 2 at this speed (the Rayleigh limit does not describe a binary impact, whose error scales
// with dt/t_c; at slower impacts it becomes more conservative, see the tutorial's README).
TEST(StabilityMap, contactRayleighBoundFailsWithinFactor2)
{
    ContactCase c;
    c.name = "slow pair";
    c.speed = 1e-3;
    const StabilityReport r = contactReport(c);
    ASSERT_NE(r.limiting.find("Rayleigh"), std::string::npos) << r.limiting;
    const double f = contactFailure(c);
    RecordProperty("failureRatio", std::to_string(f));
    expectWithinFactor2(f, "slow pair impact (Rayleigh-bound)");
}

// Explicit temperature update (seed eq. 14) of one particle convecting to a fixed fluid
// temperature: T - T_f is multiplied by (1 - dt/tau) per step, tau = m c/(hS). It overshoots
// T_f from dt = tau (the advisor's thermalExplicit) and grows from dt = 2 tau: both exact
// values, asserted to the bisection's tolerance; the growth limit is the factor-2 bound itself.
TEST(StabilityMap, explicitTemperatureFailsAtTwiceTheThermalLimit)
{
    ThermalCase c;
    const double lim = thermalLimit(c);
    // the advisor's number is m c/(hS) of the scene (round-off only)
    EXPECT_NEAR(lim / c.tau, 1, 1e-12);
    const double grows = failureRatio(
        [&](double q) { return !thermalRun(c, q, "explicit").stable; }, 0.1, 64, 8, bisectTol);
    const double overshoots = failureRatio(
        [&](double q) { return thermalRun(c, q, "explicit").oscillates; }, 0.1, 64, 8, bisectTol);
    RecordProperty("growthRatio", std::to_string(grows));
    RecordProperty("overshootRatio", std::to_string(overshoots));
    EXPECT_NEAR(grows, 2.0, 2.0 * exactTol);
    EXPECT_NEAR(overshoots, 1.0, exactTol);
    EXPECT_LE(grows, 2.0 * (1 + exactTol)) << "outside the factor 2 beyond the bisection";
    EXPECT_GE(overshoots, 0.5);
}

// The exponential integrator is the exact solution of the linear relaxation: at 10x, 100x and
// 1000x the explicit limit it neither grows nor overshoots, and matches the exact curve to
// round-off (1e-12 of the initial difference).
TEST(StabilityMap, exponentialTemperatureStableFarBeyond)
{
    ThermalCase c;
    for (double q : {10.0, 100.0, 1000.0})
    {
        const Sample s = thermalRun(c, q, "exponential");
        EXPECT_TRUE(s.stable) << "dt/limit = " << q;
        EXPECT_FALSE(s.oscillates) << "dt/limit = " << q;
        EXPECT_LT(s.error, 1e-12) << "dt/limit = " << q;
    }
}

// 100 um glass falling in air (Re_p 3.7 at the terminal speed 0.554 m/s), Brown-Lawler beta at
// the current slip before every step. Drag put into fExt from the current velocity: velocity
// Verlet's first half kick then uses the force of the step before, and a perturbation of the
// terminal speed obeys w' = w - (K/2)(w + w_prev), K = (1 + s) beta dt/m with
// s = d ln beta/d ln slip (the drag force beta(|v|) v is stiffer than beta by 1 + s); its roots
// reach |lambda| = 1 at K = 2, so the observed limit is 2/(1 + s) m/beta = 1.69 m/beta, within the
// factor 2 of the advisor's m/beta, and equal to the analysis to the bisection's tolerance.
TEST(StabilityMap, explicitDragFailsNearTheRelaxationTime)
{
    DragCase c;
    const double lim = dragLimit(c);
    EXPECT_NEAR(lim / (dragMass(c) / dragBeta(c, terminalSpeed(c))), 1, 1e-12);
    const double f = failureRatio(
        [&](double q) { return !dragRun(c, q, "explicit", false).stable; }, 0.1, 64, 8, bisectTol);
    RecordProperty("failureRatio", std::to_string(f));
    expectWithinFactor2(f, "explicit drag");
    EXPECT_NEAR(f * (1 + dragSlipExponent(c)) / 2, 1, exactTol);
}

// The library's beta/uFluid hook (exponential update, beta frozen over a step) stays stable at
// 10x, 100x and 1000x m/beta: a perturbation decays and the fall from rest settles on the
// terminal speed to 1e-9 (at dt >> m/beta the update is v' = -m g/beta(|v|), whose slope at v_t
// is s = 0.18 < 1: a contraction, 60 steps reach round-off).
TEST(StabilityMap, exactDragStableFarBeyond)
{
    DragCase c;
    const double vt = terminalSpeed(c);
    for (double q : {10.0, 100.0, 1000.0})
    {
        const Sample s = dragRun(c, q, "exact", false);
        EXPECT_TRUE(s.stable) << "dt/limit = " << q;
    }
    // the final speed itself, at 100x
    const double dt = 100 * dragLimit(c);
    System sys = dragScene(c, dt);
    const auto& p = sys.view();
    sys.initialise();
    for (int k = 0; k < 60; ++k)
    {
        sys.coupling().beta[0] = dragBeta(c, std::abs(p.v[0].z));
        sys.step();
    }
    EXPECT_NEAR(-p.v[0].z / vt, 1, 1e-9);
}

// The coupling limit -(m/beta) ln(1 - 2 alpha^2) (dem/collectiveResponse.hpp), on a dense layer
// of 144 glass spheres in water (alpha 0.476, m/beta 5.5 ms) whose fluid the experiment solves
// as the solver does, once per coupling step (experiments.hpp, "coupling").
CouplingCase floatingLayer(const char* scheme)
{
    CouplingCase c;
    c.scheme = scheme;
    c.screen = false;
    return c;
}

double couplingFailure(const CouplingCase& c, double lo, double hi)
{
    return failureRatio([&](double q) { return !couplingSample(c, q).stable; }, lo, hi, 8,
                        bisectTol);
}

// With the response applied at every DEM step (the solver's default) the law is the DEM
// step's bound, and exact for it: beta's dependence on the slip is frozen over the coupling step,
// where it cannot grow (slip exponent 0.25 < 1). Observed 1.068 (the first steps above 1 grow
// slowly and 80 coupling steps see them only from about 1.05): within 10 %.
TEST(StabilityMap, couplingResponseFailsAtTheDEMStepBound)
{
    const CouplingCase c = floatingLayer("response");
    const double f = couplingFailure(c, 0.5, 2);
    RecordProperty("failureRatio", std::to_string(f));
    expectWithinFactor2(f, "coupling, response at every DEM step");
    EXPECT_GT(f, 1.0);
    EXPECT_LT(f, 1.1);
}

// With the response frozen over the CFD step and the fluid answering the particles' mean
// velocity over the step (the solver's `collectiveResponse no`), the printed limit is safe and
// within the factor 2: observed 1.35. The linear model of that scheme with the drag's slip
// exponent says 1.465 (its spectral radius is 0.98 at 1.35): the kick of 0.1 of the slip is
// not small for a beta that varies with the slip, and the run's growth comes from that
// nonlinearity; within 15 % of the model.
TEST(StabilityMap, couplingSolverSchemeFailsWithinFactor2)
{
    const CouplingCase c = floatingLayer("mean");
    const double f = couplingFailure(c, 0.5, 4);
    RecordProperty("failureRatio", std::to_string(f));
    expectWithinFactor2(f, "coupling, frozen over the CFD step (solver)");
    EXPECT_GT(f, 1.0);
    EXPECT_NEAR(f / couplingModelRatio(c), 1, 0.15);
}

// Fluid answering the velocities at the step's end: the law as derived assumes a beta that does
// not depend on the slip; with Brown-Lawler's slip exponent s = 0.25 here the frozen part is
// (1 + s)/alpha^2 - 1 instead of 1/alpha^2 - 1 and the mode grows from 0.746 x the law (the
// model). Observed 0.768: within 5 % of the model, and below the law (this scheme is not the
// solver's: the law is not safe for it).
TEST(StabilityMap, couplingEndOfStepSchemeFollowsTheSlipModel)
{
    const CouplingCase c = floatingLayer("end");
    const double f = couplingFailure(c, 0.25, 4);
    RecordProperty("failureRatio", std::to_string(f));
    EXPECT_NEAR(f / couplingModelRatio(c), 1, 0.05);
    EXPECT_LT(f, 1.0);
}

// A layer pressed against a screen by 1.5 x its buoyant weight (48 spheres, DEM steps at half
// the contact limit) does not blow up at 8 x the law in either frozen scheme: the screen takes the
// upward half of the oscillation and the contacts damp it (the flagship's layer under its screen
// held at 3.2 x). The law is conservative there.
TEST(StabilityMap, couplingPressedLayerHoldsFarAbove)
{
    for (const char* scheme : {"end", "mean"})
    {
        CouplingCase c;
        c.scheme = scheme;
        c.nx = 4;
        c.layers = 3;
        c.steps = 40;
        const Sample s = couplingSample(c, 8);
        EXPECT_TRUE(s.stable) << scheme << ": growth " << s.error;
    }
}
