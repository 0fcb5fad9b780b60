// The narrow API of System for the coupling and for a domain-decomposed caller: each call
// does what the direct edit of the particle arrays it replaces did.
#include "pyramid.hpp"

#include <gtest/gtest.h>

using namespace thermalDEM;
using namespace thermalDEM::test;

namespace {

// Step both until both pair contacts are closed; returns the steps made.
long closePyramid(System& ref, System& other)
{
    long k = 0;
    while (k < 1000 || other.neighbours().touching() < 2)
    {
        ref.step();
        other.step();
        if (++k > 3000) break;
    }
    return k;
}

// Same state within round-off (forces summed in another order: measured 1e-14 relative in
// test_migration.cpp; bound 1e-10 as there).
void expectSame(const System& ref, const System& other)
{
    for (std::int64_t g = 0; g < 3; ++g)
    {
        const long i = ref.indexOf(g), k = other.indexOf(g);
        ASSERT_GE(k, 0) << "gid " << g;
        const Particles& P = ref.view();
        const Particles& Q = other.view();
        EXPECT_NEAR(P.x[i].x, Q.x[k].x, 1e-10 * 1e-3) << "gid " << g;
        EXPECT_NEAR(P.x[i].z, Q.x[k].z, 1e-10 * 1e-3) << "gid " << g;
        EXPECT_NEAR(P.v[i].x, Q.v[k].x, 1e-10 * (std::abs(P.v[i].x) + 1e-3)) << "gid " << g;
        EXPECT_NEAR(P.omega[i].y, Q.omega[k].y, 1e-10 * (std::abs(P.omega[i].y) + 1)) << "gid " << g;
    }
}

} // namespace

TEST(SystemApi, couplingFieldsAreTheParticlesFields)
{
    System sys = pyramid();
    const System::CouplingFields c = sys.coupling();
    ASSERT_EQ(c.n, 3u);
    c.fExt[1] = {1e-3, 0, 0};
    c.qExt[2] = 0.5;
    c.beta[0] = 1e-4;
    c.uFluid[0] = {0, 0, 0.1};
    c.hS[0] = 2e-3;
    c.TFluid[0] = 350;
    const Particles& p = sys.view();
    EXPECT_EQ(p.fExt[1].x, 1e-3);
    EXPECT_EQ(p.qExt[2], 0.5);
    EXPECT_EQ(p.beta[0], 1e-4);
    EXPECT_EQ(p.uFluid[0].z, 0.1);
    EXPECT_EQ(p.hS[0], 2e-3);
    EXPECT_EQ(p.TFluid[0], 350);
}

TEST(SystemApi, takeFluidExchangeReadsAndResets)
{
    System sys = pyramid();
    const System::CouplingFields c = sys.coupling();
    c.beta[1] = 1e-3;
    c.uFluid[1] = {0, 0, 0.2};
    c.hS[1] = 1e-3;
    c.TFluid[1] = 400;
    sys.run(10);
    const Vec3 impulse = sys.view().fluidImpulse[1];
    const double heat = sys.view().fluidHeat[1];
    EXPECT_GT(impulse.z, 0);
    EXPECT_GT(heat, 0);
    const System::FluidExchange x = sys.takeFluidExchange();
    ASSERT_EQ(x.impulse.size(), 3u);
    EXPECT_EQ(x.impulse[1], impulse);
    EXPECT_EQ(x.heat[1], heat);
    EXPECT_EQ(sys.view().fluidImpulse[1], Vec3{});
    EXPECT_EQ(sys.view().fluidHeat[1], 0.0);
}

TEST(SystemApi, replaceAndRefreshGhosts)
{
    System sys = pyramid();
    ParticleInit g;
    g.gid = 100;
    g.radius = 1e-3;
    g.x = {5e-3, 0, 1e-3};
    sys.replaceGhosts({g, g});
    EXPECT_EQ(sys.view().nOwned, 3u);
    EXPECT_EQ(sys.view().nGhost(), 2u);
    g.gid = 101;
    g.x = {0, 5e-3, 1e-3};
    sys.replaceGhosts({g});
    ASSERT_EQ(sys.view().nGhost(), 1u);
    EXPECT_EQ(sys.view().gid[3], 101);
    System::GhostState s;
    s.x = {0, 6e-3, 1e-3};
    s.v = {0, -0.1, 0};
    s.omega = {1, 2, 3};
    s.T = 310;
    sys.refreshGhosts({3}, {s});
    EXPECT_EQ(sys.view().x[3], s.x);
    EXPECT_EQ(sys.view().v[3], s.v);
    EXPECT_EQ(sys.view().omega[3], s.omega);
    EXPECT_EQ(sys.view().T[3], 310);
    EXPECT_THROW(sys.refreshGhosts({0}, {s}), InputError);      // an owned particle
    sys.replaceGhosts({});
    EXPECT_EQ(sys.view().nGhost(), 0u);
}

TEST(SystemApi, removeAndInsertOwnedMidContactChangesNothing)
{
    System ref = pyramid(), mig = pyramid();
    const long half = closePyramid(ref, mig);
    ASSERT_LE(half, 3000) << "the pyramid never closed";
    const std::vector<ParticleRecord> r = mig.removeOwned({std::size_t(mig.indexOf(0))});
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].init.gid, 0);
    EXPECT_FALSE(r[0].walls.empty());
    EXPECT_EQ(mig.view().size(), 2u);
    mig.insertOwned(r);
    EXPECT_EQ(mig.view().nOwned, 3u);
    ref.run(6000 - half);
    mig.run(6000 - half);
    expectSame(ref, mig);
}

TEST(SystemApi, removedAsGhostsThenInsertedOverTheGhost)
{
    System ref = pyramid(), mig = pyramid();
    const long half = closePyramid(ref, mig);
    ASSERT_LE(half, 3000) << "the pyramid never closed";
    const std::vector<ParticleRecord> r = mig.removeOwned({std::size_t(mig.indexOf(1))}, true);
    EXPECT_EQ(mig.view().nOwned, 2u);
    EXPECT_EQ(mig.view().size(), 3u);
    EXPECT_EQ(mig.view().gid[2], 1);       // the leaving particle is now a ghost
    mig.insertOwned(r);                     // ... and replaced by the owned particle
    EXPECT_EQ(mig.view().nOwned, 3u);
    EXPECT_EQ(mig.view().size(), 3u);
    ref.run(6000 - half);
    mig.run(6000 - half);
    expectSame(ref, mig);
    EXPECT_THROW(mig.removeOwned({7}), InputError);
}

TEST(SystemApi, noGhostsBeforeAndNoneNowBuildsNothing)
{
    System sys = pyramid();
    const long builds = sys.neighbours().builds;
    sys.replaceGhosts({});                      // none before, none now: lists unchanged
    EXPECT_EQ(sys.neighbours().builds, builds);
    ParticleInit g;
    g.gid = 100;
    g.radius = 1e-3;
    g.x = {5e-3, 0, 1e-3};
    sys.replaceGhosts({g});
    EXPECT_EQ(sys.neighbours().builds, builds + 1);
    sys.replaceGhosts({});                      // the ghost goes: one build
    EXPECT_EQ(sys.neighbours().builds, builds + 2);
}

TEST(SystemApi, ghostHistoryRestoredOnTheGhost)
{
    // gid 0 as a ghost of a system that owns gids 1 and 2: the pairs listed on it (it has
    // the smaller gid) get the history its owner (ref) has for them
    System ref = pyramid(), other = pyramid();
    const long half = closePyramid(ref, other);
    ASSERT_LE(half, 3000) << "the pyramid never closed";
    const std::size_t i0 = std::size_t(ref.indexOf(0));
    const std::vector<HistoryRecord> h = ref.pairHistory(i0);
    ASSERT_FALSE(h.empty());
    const std::vector<ParticleRecord> r = other.removeOwned({std::size_t(other.indexOf(0))});
    other.replaceGhosts({r[0].init});                       // back as a ghost, no history
    ASSERT_EQ(other.view().nGhost(), 1u);
    EXPECT_TRUE(other.pairHistory(std::size_t(other.indexOf(0))).empty());
    EXPECT_FALSE(other.restoreGhostHistory(42, h));                    // no such ghost
    ASSERT_TRUE(other.restoreGhostHistory(0, h));
    const long g = other.indexOf(0);
    ASSERT_GE(g, long(other.view().nOwned));                          // still a ghost
    const std::vector<HistoryRecord> back = other.pairHistory(std::size_t(g));
    ASSERT_EQ(back.size(), h.size());
    for (std::size_t k = 0; k < h.size(); ++k)
    {
        EXPECT_EQ(back[k].partnerGid, h[k].partnerGid);
        EXPECT_EQ(back[k].state.shear, h[k].state.shear);      // copied, exactly
        EXPECT_EQ(back[k].state.vn0, h[k].state.vn0);
    }
    EXPECT_EQ(other.view().x[g], ref.view().x[i0]);                    // state kept
}

TEST(SystemApi, holdStepMovesNothingAndHeatsByQExt)
{
    System sys = pyramid();
    const Particles& P = sys.view();
    const Vec3 x0 = P.x[0];
    const double T0 = P.T[0], mc = 1 / P.invHeatCapacity[0];
    const Vec3 v0 = P.v[0];
    const System::CouplingFields c = sys.coupling();
    c.beta[0] = 2e-4;
    c.uFluid[0] = {0, 0, 0.1};
    c.qExt[0] = 0.3;
    sys.holdStep(1e-3);
    EXPECT_EQ(P.x[0], x0);
    EXPECT_EQ(P.v[0], v0);
    // T += q dt/(m c): 0.3 W over 1 ms; rounding only
    EXPECT_NEAR(P.T[0], T0 + 0.3 * 1e-3 / mc, 1e-12 * T0);
    // J = beta dt (u_f - v)
    EXPECT_NEAR(P.fluidImpulse[0].z, 2e-4 * 1e-3 * (0.1 - v0.z), 1e-18);
    EXPECT_NEAR(P.fluidImpulse[0].x, 2e-4 * 1e-3 * (0 - v0.x), 1e-18);
    EXPECT_EQ(sys.steps(), 0);
}

TEST(SystemApi, restoreLastForcesOfTheOwnedParticles)
{
    System sys = pyramid();
    const std::vector<Vec3> f = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}, t = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
    sys.restoreLastForces(f, t, {0.1, 0.2, 0.3});
    EXPECT_EQ(sys.view().f[1], f[1]);
    EXPECT_EQ(sys.view().torque[2], t[2]);
    EXPECT_EQ(sys.view().Q[0], 0.1);
    EXPECT_THROW(sys.restoreLastForces(f, t, {0.1}), InputError);
}

// A decomposed caller's afterDrift hook may ask for a list rebuild at any step (a neighbour
// rank rebuilds): the lists then hold other non-touching pairs, but every force is the same,
// so the particles move bit for bit as without the hook. Here it asks at every step.
TEST(SystemApi, rebuildAskedByAfterDriftChangesNothing)
{
    long asked = 0;
    System ref = pyramid();
    System every = pyramid([&asked](bool) { ++asked; return true; });
    const long buildsAtStart = every.neighbours().builds;
    const long n = 6000;          // the pyramid closes its two contacts within ~1000 steps
    ref.run(n);
    every.run(n);
    EXPECT_EQ(asked, n);
    EXPECT_EQ(every.neighbours().builds - buildsAtStart, n);     // one rebuild per step
    EXPECT_LT(ref.neighbours().builds - buildsAtStart, n / 10);  // the skin's own, far fewer
    EXPECT_EQ(every.neighbours().touching(), ref.neighbours().touching());
    for (std::int64_t g = 0; g < 3; ++g)
    {
        const long i = ref.indexOf(g), k = every.indexOf(g);
        ASSERT_GE(k, 0) << "gid " << g;
        const Particles& P = ref.view();
        const Particles& Q = every.view();
        for (int c = 0; c < 3; ++c)
        {
            EXPECT_EQ(P.x[i][c], Q.x[k][c]) << "gid " << g << " x[" << c << "]";
            EXPECT_EQ(P.v[i][c], Q.v[k][c]) << "gid " << g << " v[" << c << "]";
            EXPECT_EQ(P.omega[i][c], Q.omega[k][c]) << "gid " << g << " omega[" << c << "]";
        }
        EXPECT_EQ(P.T[i], Q.T[k]) << "gid " << g;
    }
}
