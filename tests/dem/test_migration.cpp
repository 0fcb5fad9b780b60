// Migration: a particle taken out and put back mid-contact (as it would move from one owner to
// another) carries its contact history, so the run continues exactly as without migration.
#include "pyramid.hpp"

#include <gtest/gtest.h>

using namespace thermalDEM;
using namespace thermalDEM::test;

TEST(Migration, extractAndInsertMidContactChangesNothing)
{
    System ref = pyramid(), mig = pyramid();
    const long total = 6000;
    long half = 0;
    // advance both to a moment with both pair contacts closed (b on a and c; all on the floor)
    while (half < 1000 || mig.neighbours().touching() < 2)
    {
        ref.step();
        mig.step();
        ASSERT_LT(++half, total / 2) << "the pyramid never closed";
    }
    const ParticleRecord r = mig.extractParticle(std::size_t(mig.indexOf(0)));
    EXPECT_FALSE(r.ownPairs.empty() && r.heldByPartners.empty());
    EXPECT_FALSE(r.walls.empty());
    EXPECT_EQ(mig.view().size(), 2u);
    mig.insertParticle(r);
    ref.run(total - half);
    mig.run(total - half);
    for (std::int64_t g = 0; g < 3; ++g)
    {
        const auto& P = ref.view();
        const auto& Q = mig.view();
        const long i = ref.indexOf(g), k = mig.indexOf(g);
        // the moved particle is stored last, so forces are summed in another order: round-off
        // differences only (measured 1e-14 relative, bound 1e-10); losing the history instead
        // changes the velocity by about 10 % (next test)
        EXPECT_NEAR(P.x[i].x, Q.x[k].x, 1e-10 * 1e-3) << "gid " << g;
        EXPECT_NEAR(P.x[i].z, Q.x[k].z, 1e-10 * 1e-3) << "gid " << g;
        EXPECT_NEAR(P.v[i].x, Q.v[k].x, 1e-10 * (std::abs(P.v[i].x) + 1e-3)) << "gid " << g;
        EXPECT_NEAR(P.omega[i].y, Q.omega[k].y, 1e-10 * (std::abs(P.omega[i].y) + 1)) << "gid " << g;
    }
}

// Without the history the trajectory would differ: the test above can fail.
TEST(Migration, losingTheHistoryIsVisible)
{
    System ref = pyramid(), mig = pyramid();
    long half = 0;
    while (half < 1000 || mig.neighbours().touching() < 2)
    {
        ref.step();
        mig.step();
        ASSERT_LT(++half, 3000) << "the pyramid never closed";
    }
    ParticleRecord r = mig.extractParticle(std::size_t(mig.indexOf(0)));
    r.ownPairs.clear();
    r.heldByPartners.clear();
    r.walls.clear();
    mig.insertParticle(r);
    ref.run(2000);
    mig.run(2000);
    const long i = ref.indexOf(0), k = mig.indexOf(0);
    EXPECT_GT(std::abs(ref.view().v[i].x - mig.view().v[k].x),
              1e-3 * std::abs(ref.view().v[i].x));
}

// Restart: a new System built from a saved state (positions, velocities, spins, temperatures,
// last forces) plus contactHistory() continues like the original run.
TEST(Migration, restartFromSavedStateAndHistory)
{
    System ref = pyramid();
    long k = 0;
    while (k < 1000 || ref.neighbours().touching() < 2)
    {
        ref.step();
        ASSERT_LT(++k, 3000) << "the pyramid never closed";
    }
    const auto history = ref.contactHistory();
    EXPECT_GE(history.size(), 4u);      // two pairs and at least two floor contacts
    const Particles saved = ref.view();

    System fresh = [&]()
    {
        System sys = glassSystem();
        for (std::size_t i = 0; i < saved.nOwned; ++i)
        {
            ParticleInit p;
            p.gid = saved.gid[i];
            p.x = saved.x[i];
            p.v = saved.v[i];
            p.omega = saved.omega[i];
            p.radius = saved.radius[i];
            p.T = saved.T[i];
            sys.addParticle(p);
        }
        addFloor(sys);
        return sys;
    }();
    fresh.initialise();
    const auto& P = fresh.view();
    // velocity Verlet starts from the last step's forces (heat rates: fresh's own, as before)
    fresh.restoreLastForces({saved.f.begin(), saved.f.begin() + saved.nOwned},
                            {saved.torque.begin(), saved.torque.begin() + saved.nOwned},
                            {P.Q.begin(), P.Q.begin() + P.nOwned});
    EXPECT_EQ(fresh.restoreContactHistory(history), history.size());
    ref.run(2000);
    fresh.run(2000);
    for (std::int64_t g = 0; g < 3; ++g)
    {
        const long i = ref.indexOf(g), j = fresh.indexOf(g);
        const auto& A = ref.view();
        // same particles in the same order, same history: the same arithmetic up to round-off
        // (bound as in the migration test; losingTheHistoryIsVisible shows what is at stake)
        EXPECT_NEAR(A.v[i].x, P.v[j].x, 1e-10 * (std::abs(A.v[i].x) + 1e-3)) << "gid " << g;
        EXPECT_NEAR(A.omega[i].y, P.omega[j].y, 1e-10 * (std::abs(A.omega[i].y) + 1)) << "gid " << g;
        EXPECT_NEAR(A.x[i].z, P.x[j].z, 1e-13) << "gid " << g;
    }
}
