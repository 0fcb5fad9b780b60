// Stability advisor: both sides of the DEM time-step limit, and the refusal.
#include "impact.hpp"

#include <gtest/gtest.h>

using namespace thermalDEM;
using namespace thermalDEM::test;

namespace {

// Sphere dropped on a plane of its material at 1 m/s (restitution e; 1: elastic).
System dropOnPlane(double dt, bool allowUnstable, double maxImpactSpeed = 1.0, double e = 1.0)
{
    MaterialTable mats;
    mats.add(material("soft", 1e7, 0.3, 2500, e, 0.0));
    DEMSettings s = quietSettings(dt);
    s.allowUnstableTimeStep = allowUnstable;
    s.maxImpactSpeed = maxImpactSpeed;
    System sys(mats, s);
    ParticleInit p;
    p.radius = 1e-3;
    p.x = {0, 0, 1.001e-3};
    p.v = {0, 0, -1.0};
    sys.addParticle(p);
    PlaneWall w;
    w.name = "floor";
    sys.addWall(w);
    return sys;
}

double limitFor(double maxImpactSpeed)
{
    System probe = dropOnPlane(1e-12, false, maxImpactSpeed);
    probe.initialise();
    return probe.stability().dtMechanical;
}

} // namespace

TEST(Stability, reportNamesTheTimeScales)
{
    System sys = dropOnPlane(1e-7, false);
    sys.initialise();
    const auto& r = sys.stability();
    const double m = 2500 * 4.0 / 3.0 * M_PI * 1e-9;
    const double Es = effectiveModulus(1e7, 0.3, 1e7, 0.3);
    // the report's numbers are the laws' numbers (same formulas, round-off only)
    EXPECT_NEAR(r.rayleigh / rayleighTimeStep(1e-3, 2500, 1e7, 0.3), 1, 1e-12);
    EXPECT_NEAR(r.contactDuration / hertzContactDuration(0.5 * m, Es, 0.5e-3, 1.0), 1, 1e-12);
    EXPECT_NE(r.text().find("Rayleigh"), std::string::npos);
}

// Just below the limit, an elastic impact conserves energy to 1e-3: a particle pair meeting at
// the largest expected (relative) impact speed, the contact the limit is made from, and a wall.
TEST(Stability, justBelowTheLimitEnergyIsConserved)
{
    const double dt = 0.99 * limitFor(1.0);
    MaterialTable mats;
    mats.add(material("soft", 1e7, 0.3, 2500, 1.0, 0.0));
    DEMSettings s = quietSettings(dt);
    s.maxImpactSpeed = 1.0;
    System pair(mats, s);
    ParticleInit a, b;
    a.radius = b.radius = 1e-3;
    a.x = {-1.0001e-3, 0, 0};
    b.x = {1.0001e-3, 0, 0};
    a.v = {0.5, 0, 0};
    b.v = {-0.5, 0, 0};
    pair.addParticle(a);
    pair.addParticle(b);
    const auto r = runImpact(pair);
    // the tolerance: kinetic energy after / before = e^2 within 1e-3 of 1
    EXPECT_NEAR((r.v1.x * r.v1.x + r.v2.x * r.v2.x) / 0.5, 1.0, 1e-3);
    EXPECT_EQ(r.energyGainContacts, 0);

    System wall = dropOnPlane(dt, false);
    const auto w = runImpact(wall);
    EXPECT_NEAR(w.v1.z * w.v1.z, 1.0, 1e-3);       // same tolerance, wall contact
    EXPECT_EQ(w.energyGainContacts, 0);
}

// Above the limit without opt-out: refused, naming the limit, its value and remedies.
TEST(Stability, aboveTheLimitIsRefused)
{
    const double lim = limitFor(1.0);
    System sys = dropOnPlane(2 * lim, false);
    try
    {
        sys.initialise();
        FAIL() << "dt = 2x limit accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.keyword(), "dt");
        EXPECT_NE(e.valid().find("Hertz contact time"), std::string::npos) << e.what();
        EXPECT_NE(e.valid().find("remedies"), std::string::npos) << e.what();
        EXPECT_NE(e.valid().find(str(lim)), std::string::npos) << e.what();
    }
}

// Well above the limit with the opt-out: the explicit scheme gains energy in the impact, and
// the library detects it and says so.
TEST(Stability, wellAboveTheLimitEnergyGainIsDetected)
{
    const double lim = limitFor(1.0);
    System sys = dropOnPlane(8 * lim, true);
    const auto r = runImpact(sys);
    EXPECT_GT(r.v1.z, 1.02);                     // it did gain energy: rebound faster than 1 m/s
    EXPECT_GE(r.energyGainContacts, 1);          // ... and that was detected
    EXPECT_GT(sys.diagnostics().worstReboundRatio, 1.02);
    EXPECT_NE(sys.diagnostics().lastWarning.find("created energy"), std::string::npos);
}

// The explicit temperature integrator is refused above m c/(sum H + h S); the exponential one
// accepts the same step and relaxes to the fluid temperature without overshoot.
TEST(Stability, thermalLimitAndExponentialIntegrator)
{
    MaterialTable mats;
    mats.add(material("m", 1e7, 0.3, 2500, 1.0, 0.0));
    const double R = 1e-3, m = 2500 * 4.0 / 3.0 * M_PI * R * R * R, c = 1000;
    const double hS = 10 * m * c / 1e-5;         // relaxation time 1e-6 s, dt 1e-5 s
    for (const char* integ : {"explicit", "exponential"})
    {
        DEMSettings s = quietSettings(1e-5);
        s.temperatureIntegrator = integ;
        System sys(mats, s);
        ParticleInit p;
        p.radius = R;
        p.T = 300;
        sys.addParticle(p);
        sys.coupling().hS[0] = hS;
        sys.coupling().TFluid[0] = 400;
        if (std::string(integ) == "explicit")
        {
            EXPECT_THROW(sys.initialise(), InputError);
            continue;
        }
        sys.initialise();
        sys.step();
        // exact exponential: T = Tf + (T0 - Tf) exp(-hS dt/(m c)) (round-off only)
        EXPECT_NEAR(sys.view().T[0], 400 - 100 * std::exp(-hS * 1e-5 / (m * c)), 1e-9);
        // the fluid gave exactly what the particle gained (round-off only)
        EXPECT_NEAR(sys.view().fluidHeat[0], m * c * (sys.view().T[0] - 300), 1e-9);
    }
}

// Coupling fields set after initialise() are checked on request: a convective conductance
// that makes the explicit integrator unstable is refused by reassessStability().
TEST(Stability, reassessAfterCouplingFieldsChange)
{
    MaterialTable mats;
    mats.add(material("m", 1e7, 0.3, 2500, 1.0, 0.0));
    System sys(mats, quietSettings(1e-5));
    ParticleInit p;
    p.radius = 1e-3;
    sys.addParticle(p);
    sys.initialise();
    const double mc = sys.view().mass[0] * 1000;
    sys.coupling().hS[0] = 0.5 * mc / 1e-5;                 // limit 2e-5 s: still fine
    EXPECT_NEAR(sys.reassessStability().thermalExplicit, 2e-5, 1e-17);   // m c / hS exactly
    sys.coupling().hS[0] = 10 * mc / 1e-5;                  // limit 1e-6 s < dt
    EXPECT_THROW(sys.reassessStability(), InputError);
}

// dt 0 asks for the advisor's largest advised step: the mechanical limit that keeps a damped
// impact's restitution to 1e-3 (t_c / restitutionContactSteps(0.9), below the refusal at
// t_c/20), named as the contact limit; the impact then realises e = 0.9 to 1e-3.
TEST(Stability, zeroDtTakesTheLimitThatHoldsTheRestitution)
{
    System sys = dropOnPlane(0, false, 1.0, 0.9);
    sys.initialise();
    const auto& r = sys.stability();
    EXPECT_EQ(sys.settings().dt, r.dtLimit);
    EXPECT_EQ(r.bound, "contact");
    EXPECT_NEAR(r.dtLimit * restitutionContactSteps(0.9) / r.contactDuration, 1, 1e-12);
    EXPECT_LT(r.dtLimit, r.dtRefused);
    const auto out = runImpact(sys);
    EXPECT_NEAR(out.v1.z, 0.9, 1e-3);
}

// setTimeStep: a step below the limit is taken, one between the restitution limit and the
// refusal is taken with a warning, one above the refusal is refused and the old step kept.
TEST(Stability, setTimeStepChecksTheNewStep)
{
    MaterialTable mats;
    mats.add(material("soft", 1e7, 0.3, 2500, 0.9, 0.0));
    std::string logged;
    DEMSettings s = quietSettings(0);
    s.maxImpactSpeed = 1.0;
    s.log = [&](const std::string& line) { logged += line; };
    System sys(mats, s);
    ParticleInit p;
    p.radius = 1e-3;
    sys.addParticle(p);
    sys.initialise();
    const auto& r = sys.stability();
    sys.setTimeStep(0.5 * r.dtLimit);
    EXPECT_EQ(sys.settings().dt, 0.5 * r.dtLimit);
    logged.clear();
    const double between = 0.5 * (r.dtMechanical + r.dtRefused);
    sys.setTimeStep(between);
    EXPECT_EQ(sys.settings().dt, between);
    EXPECT_NE(logged.find("restitution"), std::string::npos) << logged;
    EXPECT_THROW(sys.setTimeStep(2 * r.dtRefused), InputError);
    EXPECT_EQ(sys.settings().dt, between);
    EXPECT_THROW(sys.setTimeStep(0), InputError);
}

// A contactSteps above the restitution count: the advised step is the refusal limit itself,
// never above it (dt 0 must be accepted), still named the contact limit.
TEST(Stability, advisedStepNeverAboveTheRefusal)
{
    MaterialTable mats;
    mats.add(material("soft", 1e7, 0.3, 2500, 0.9, 0.0));
    DEMSettings s = quietSettings(0);
    s.maxImpactSpeed = 1.0;
    s.contactSteps = 100;       // restitutionContactSteps(0.9) is 38
    System sys(mats, s);
    ParticleInit p;
    p.radius = 1e-3;
    sys.addParticle(p);
    sys.initialise();           // would throw if dtLimit were above the refusal
    const auto& r = sys.stability();
    EXPECT_EQ(r.dtLimit, r.dtRefused);
    EXPECT_NEAR(r.dtLimit * 100 / r.contactDuration, 1, 1e-12);
    EXPECT_EQ(r.bound, "contact");
}

// Two materials and two sizes: a small soft sphere striking a large stiff one has a shorter
// contact than either material's own pair (E* of the pair nearly twice the soft one's, m* the
// small sphere's whole mass), so the advisor must take the cross pair. Its contact time is
// checked against the collision itself, run at 1/2000 of it: the measured duration of an
// elastic Hertz impact equals the analytic t_c to the step (Johnson 1985, Contact Mechanics,
// sec. 11.4), so the advisor's figure may not exceed it by more than 1 %. Taking only the
// self pairs, as for one material, gave 11 % more (7.07e-5 s against 6.39e-5 s).
TEST(Stability, crossMaterialPairOfUnequalSpheresBindsTheContactTime)
{
    MaterialTable mats;
    mats.add(material("soft", 1e7, 0.3, 1000));
    mats.add(material("stiff", 1e9, 0.3, 8000));
    auto build = [&](double dt)
    {
        DEMSettings s = quietSettings(dt);
        s.maxImpactSpeed = 1.0;
        System sys(mats, s);
        ParticleInit small, large;
        small.radius = 0.5e-3;
        large.radius = 4e-3;
        large.material = 1;
        small.x = {-(0.5e-3 + 1e-7), 0, 0};
        large.x = {4e-3, 0, 0};
        small.v = {1.0, 0, 0};
        sys.addParticle(small);
        sys.addParticle(large);
        return sys;
    };
    System probe = build(1e-12);
    probe.initialise();
    const double advised = probe.stability().contactDuration;
    System run = build(advised / 2000);
    const double measured = runImpact(run).duration;
    EXPECT_LT(advised, measured * 1.01);
    EXPECT_GT(advised, measured * 0.95);     // and not far below it (the bound is the pair's)
}

// An empty start fed by injection: with the impact speed estimated (maxImpactSpeed 0) there
// is no particle to estimate it from, and the speed the injected ones may bring must bound
// it. Two spheres of 1 mm radius expected at 1 m/s: the advisor's contact time is checked against the
// measured duration of their impact at 1 m/s (run at 1/2000 of it; Hertz, Johnson 1985,
// Contact Mechanics, sec. 11.4), within +1 % / -5 %. Without the expected speed the
// estimate fell back to 1e-3 m/s, a contact time 1000^(1/5) = 4x too long.
TEST(Stability, emptyStartTakesTheSpeedOfParticlesExpected)
{
    MaterialTable mats;
    mats.add(material("soft", 1e7, 0.3, 2500));
    DEMSettings s = quietSettings(0);
    s.maxImpactSpeed = 0;
    System empty(mats, s);
    EXPECT_THROW(empty.expectParticles(0, 1e-3, 1e-3, -1), InputError);
    empty.expectParticles(0, 1e-3, 1e-3, 1.0);
    empty.initialise();
    EXPECT_NEAR(empty.stability().impactSpeed, 1.0, 1e-12);
    const double advised = empty.stability().contactDuration;

    DEMSettings sr = quietSettings(advised / 2000);
    sr.maxImpactSpeed = 1.0;
    System run(mats, sr);
    ParticleInit a, b;
    a.radius = b.radius = 1e-3;
    a.x = {-(1e-3 + 1e-7), 0, 0};
    b.x = {1e-3, 0, 0};
    a.v = {1.0, 0, 0};
    run.addParticle(a);
    run.addParticle(b);
    const double measured = runImpact(run).duration;
    EXPECT_LT(advised, measured * 1.01);
    EXPECT_GT(advised, measured * 0.95);
}

// A restart keeps the impact speed its run assessed (keptImpactSpeed, maxImpactSpeed 0)
// instead of estimating it again from the particles it starts with, so that demDeltaT auto
// takes the same step; particles expected faster (an injection added) still raise it. A
// sphere at 2 m/s would be estimated at 4 m/s plus its fall.
TEST(Stability, keptImpactSpeedReplacesTheEstimateAndExpectedSpeedsRaiseIt)
{
    MaterialTable mats;
    mats.add(material("soft", 1e7, 0.3, 2500));
    auto report = [&](double kept, double expectedSpeed)
    {
        DEMSettings s = quietSettings(0);
        s.maxImpactSpeed = 0;
        s.keptImpactSpeed = kept;
        System sys(mats, s);
        ParticleInit a;
        a.radius = 1e-3;
        a.v = {2.0, 0, 0};
        sys.addParticle(a);
        if (expectedSpeed > 0) sys.expectParticles(0, 1e-3, 1e-3, expectedSpeed);
        sys.initialise();
        return sys.stability().impactSpeed;
    };
    EXPECT_GE(report(0, 0), 4.0);               // estimated: twice the fastest particle and more
    EXPECT_EQ(report(0.5, 0), 0.5);             // kept
    EXPECT_EQ(report(0.5, 1.5), 1.5);           // raised by a faster injection
}
