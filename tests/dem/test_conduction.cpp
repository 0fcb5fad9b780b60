// Contact conduction, seed eq. 10: H = 2 lambda_h a with the Hertz contact radius.
#include "impact.hpp"

#include <gtest/gtest.h>

#include <utility>

using namespace thermalDEM;
using namespace thermalDEM::test;

namespace {

Material conductor(double lambda)
{
    Material m = material("Al", 1e8, 0.3, 2700, 0.5, 0.3);
    m.lambda = lambda;
    m.cp = 900;
    return m;
}

// Overlap at which two bodies press with force F: F = 4/3 E* sqrt(R*) delta^1.5.
double overlapFor(double F, double Es, double Rs)
{
    return std::pow(3 * F / (4 * Es * std::sqrt(Rs)), 2.0 / 3.0);
}

// Two static particles of radii Ri, Rj held together by opposite external forces F [N] exchange
// heat at H = 2 lambda_h a, a = (3 F R*/(4 E*))^(1/3), R* = Ri Rj/(Ri + Rj) (Hertz 1882;
// Johnson 1985, sec. 4.2). Returns Q of particle i over the expected one, and that of j.
std::pair<double, double> pressedPair(double Ri, double Rj, double F)
{
    const double li = 200, lj = 50;
    MaterialTable mats;
    Material a = conductor(li), b = conductor(lj);
    b.name = "b";
    mats.add(a);
    mats.add(b);
    const double Es = effectiveModulus(1e8, 0.3, 1e8, 0.3), Rs = Ri * Rj / (Ri + Rj);
    const double d = overlapFor(F, Es, Rs);
    System sys(mats, quietSettings(1e-6));
    ParticleInit p, q;
    p.radius = Ri;
    q.radius = Rj;
    p.x = {-(Ri - 0.5 * d), 0, 0};
    q.x = {Rj - 0.5 * d, 0, 0};
    p.T = 400;
    q.T = 300;
    q.material = 1;
    sys.addParticle(p);
    sys.addParticle(q);
    const System::CouplingFields c = sys.coupling();
    c.fExt[0] = {F, 0, 0};      // press together: the contact force balances these
    c.fExt[1] = {-F, 0, 0};
    const auto& P = sys.view();
    sys.initialise();
    sys.run(19);
    const double T0 = P.T[0], T1 = P.T[1];      // temperatures the last step's Q is made from
    sys.step();
    const double aExpected = std::cbrt(3 * F * Rs / (4 * Es));
    const double H = 2 * (2 * li * lj / (li + lj)) * aExpected;
    const double Qexpected = H * (T1 - T0);
    return {P.Q[0] / Qexpected, P.Q[1] / -Qexpected};
}

} // namespace

// 1e-6: the tolerance; the pair stays at the equilibrium overlap to round-off
TEST(Conduction, pressedPairConductance)
{
    const auto r = pressedPair(1e-3, 1e-3, 0.5);
    EXPECT_NEAR(r.first, 1, 1e-6);
    EXPECT_NEAR(r.second, 1, 1e-6);
}

// Unequal spheres (1:4), as in a bed of two sizes: the contact radius from R* of the pair.
// The equal-sphere R* = R/2 of the smaller one instead (a 15 % smaller a) made it fail.
TEST(Conduction, pressedPairOfUnequalSpheres)
{
    const auto r = pressedPair(0.5e-3, 2e-3, 0.1);   // overlap 3 % of the smaller radius
    EXPECT_NEAR(r.first, 1, 1e-6);
    EXPECT_NEAR(r.second, 1, 1e-6);
}

// A particle pressed on a wall at fixed temperature: H = 2 lambda_h a with R* = R.
TEST(Conduction, pressedOnHotWall)
{
    const double R = 1e-3, F = 0.2, l = 100;
    MaterialTable mats;
    mats.add(conductor(l));
    const double Es = effectiveModulus(1e8, 0.3, 1e8, 0.3);
    const double d = overlapFor(F, Es, R);
    System sys(mats, quietSettings(1e-6));
    ParticleInit p;
    p.radius = R;
    p.x = {0, 0, R - d};
    p.T = 300;
    sys.addParticle(p);
    PlaneWall w;
    w.name = "hot";
    w.thermal.adiabatic = false;
    w.thermal.T = 500;
    sys.addWall(w);
    sys.coupling().fExt[0] = {0, 0, -F};
    sys.initialise();
    sys.run(19);
    const double T0 = sys.view().T[0];
    sys.step();
    const double H = 2 * l * std::cbrt(3 * F * R / (4 * Es));
    // 1e-6: as above, static contact at the equilibrium overlap
    EXPECT_NEAR(sys.view().Q[0] / (H * (500 - T0)), 1, 1e-6);
}

// A chain of particles between a hot and a cold wall, pressed to a uniform force, reaches the
// steady profile of conductances in series: equal temperature steps between the particles.
TEST(Conduction, chainBetweenWallsReachesLinearProfile)
{
    const int N = 6;
    const double R = 1e-3, F = 0.5, Th = 400, Tc = 300;
    MaterialTable mats;
    Material m = conductor(200);
    m.cp = 0.9;          // small heat capacity: steady state in a few thousand steps
    mats.add(m);
    const double Es = effectiveModulus(1e8, 0.3, 1e8, 0.3);
    const double dpp = overlapFor(F, Es, 0.5 * R), dpw = overlapFor(F, Es, R);
    DEMSettings s = quietSettings(2e-6);
    s.temperatureIntegrator = "explicit";
    System sys(mats, s);
    double x = R - dpw;
    for (int k = 0; k < N; ++k)
    {
        ParticleInit p;
        p.radius = R;
        p.x = {x, 0, 0};
        p.T = 300;
        sys.addParticle(p);
        x += 2 * R - dpp;
    }
    const double L = x - (2 * R - dpp) + R - dpw;
    PlaneWall hot, cold;
    hot.name = "hot";
    hot.normal = {1, 0, 0};
    hot.thermal = {false, Th};
    cold.name = "cold";
    cold.point = {L, 0, 0};
    cold.normal = {-1, 0, 0};
    cold.thermal = {false, Tc};
    sys.addWall(hot);
    sys.addWall(cold);
    sys.initialise();
    // series conductances: wall - p0 - p1 ... - p(N-1) - wall
    const double Hpw = 2 * 200 * std::sqrt(R * dpw), Hpp = 2 * 200 * std::sqrt(0.5 * R * dpp);
    const double q = (Th - Tc) / (2 / Hpw + (N - 1) / Hpp);
    const double mc = 2700 * 4.0 / 3.0 * M_PI * R * R * R * 0.9;
    const double tau = mc / Hpp * N * N;    // slowest diffusive mode, generously
    sys.run(long(20 * tau / 2e-6));
    const auto& P = sys.view();
    for (int k = 0; k < N; ++k)
    {
        const long i = sys.indexOf(k);
        const double expected = Th - q / Hpw - k * q / Hpp;
        // 1e-6 K: converged (20 slowest time constants, e^-20 of 100 K) and static contacts
        EXPECT_NEAR(P.T[i], expected, 1e-6) << "particle " << k;
    }
}
