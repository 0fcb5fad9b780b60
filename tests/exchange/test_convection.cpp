// Convection: Gunn and Ranz-Marshall against the reference table, their Re -> 0 limits, the
// conductance hS, the wall Nusselt number, and lumped heating of one particle (test-local
// integrators: the production temperature integrator belongs to the DEM engine).
#include "thermalDEM/exchange/convection.hpp"
#include "thermalDEM/exchange/wallConvection.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace thermalDEM;
using namespace thermalDEM::exchange;

namespace {
constexpr double pi = 3.14159265358979323846;
}

// Reference data sec. 4 (computed, eps = 1, Pr = 0.71), printed to 4 significant digits.
TEST(Gunn, referenceTable)
{
    const double Re[] = {1.0, 10.0, 100.0, 1000.0};
    const double gunn[] = {3.365, 4.561, 8.050, 21.57};
    const double ranz[] = {2.535, 3.693, 7.353, 18.93};
    for (int k = 0; k < 4; ++k)
    {
        // half a unit in the 4th digit: the table is rounded there
        EXPECT_NEAR(Gunn(Re[k], 0.71, 1.0), gunn[k], 0.5e-3 * (k == 3 ? 10 : 1)) << Re[k];
        EXPECT_NEAR(RanzMarshall(Re[k], 0.71, 1.0), ranz[k], 0.5e-3 * (k == 3 ? 10 : 1)) << Re[k];
    }
}

TEST(Gunn, stagnantLimits)
{
    // Re -> 0: Nu -> 7 - 10 eps + 5 eps^2, i.e. 2 (conduction to an unbounded fluid) at eps = 1;
    // exact at Re = 0 (rounding only)
    for (double eps : {1.0, 0.8, 0.6, 0.4})
    {
        EXPECT_NEAR(Gunn(0.0, 7.0, eps), 7.0 - 10.0 * eps + 5.0 * eps * eps, 1e-14) << eps;
    }
    EXPECT_NEAR(RanzMarshall(0.0, 7.0, 1.0), 2.0, 1e-15);
    // small Re: the leading correction of Gunn is 0.7 Re^0.2 Pr^(1/3) times (7 - 10 eps + 5 eps^2)
    // (the Re^0.7 term is Re^0.5 smaller); at Re = 1e-6 it dominates the rest by 1e3
    const double Re = 1e-6, Pr = 0.71, eps = 1.0;
    const double leading = 2.0 * 0.7 * std::pow(Re, 0.2) * std::cbrt(Pr);
    EXPECT_NEAR((Gunn(Re, Pr, eps) - 2.0) / leading, 1.0, 2e-3);
    // Ranz-Marshall: Nu - 2 = 0.6 Re^(1/2) Pr^(1/3) exactly
    EXPECT_NEAR(RanzMarshall(Re, Pr, 1.0) - 2.0, 0.6 * std::sqrt(Re) * std::cbrt(Pr), 1e-15);
}

TEST(Gunn, denserBedTransfersMore)
{
    // at fixed superficial Re, Gunn's Nu rises as eps falls (his fig. 1): physical, not a fit
    EXPECT_GT(Gunn(120.0, 7.0, 0.6), Gunn(120.0, 7.0, 0.8));
    EXPECT_GT(Gunn(120.0, 7.0, 0.8), Gunn(120.0, 7.0, 1.0));
}

TEST(ParticleConductance, isNuLambdaPiD)
{
    // seed's case: Al d = 1.5 mm in water (lambda 0.6, Pr = 4200 * 1e-3 / 0.6 = 7), eps 0.75,
    // slip 0.16 m/s interstitial -> Re_p = 0.75 * 1.5e-3 * 0.16 / 1e-6 = 180
    const ConvectionInput in{1.5e-3, 0.75, 0.16, 1e-6, 0.6, 7.0};
    const double Nu = Gunn(180.0, 7.0, 0.75);
    const double G = particleConductance(&Gunn, in);
    EXPECT_NEAR(G, Nu * 0.6 / 1.5e-3 * pi * 1.5e-3 * 1.5e-3, 1e-12 * G);  // rounding only
    // h = Nu lambda / d is of order 1e4 W/(m2 K) for these inputs (reference data sec. 5 note)
    EXPECT_GT(heatTransferCoefficient(Nu, 0.6, 1.5e-3), 5e3);
    EXPECT_LT(heatTransferCoefficient(Nu, 0.6, 1.5e-3), 3e4);
}

TEST(ConvectionSelection, byNameAndUnknownName)
{
    EXPECT_EQ(selectConvection("Gunn"), &Gunn);
    EXPECT_EQ(selectConvection("RanzMarshall"), &RanzMarshall);
    EXPECT_EQ(selectConvection(defaultConvectionModel), &Gunn);  // the seed's law by default
    try
    {
        selectConvection("gunn");
        FAIL() << "unknown convection law accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.keyword(), "convectionModel");
        EXPECT_EQ(e.valid(), "one of (Gunn RanzMarshall)");
    }
}

TEST(ConvectionInputErrors, nameKeywordAndValue)
{
    try
    {
        Gunn(100.0, 7.0, 1.5);
        FAIL() << "eps = 1.5 accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.keyword(), "voidFraction");
        EXPECT_EQ(e.value(), "1.5");
    }
    EXPECT_THROW(Gunn(-1.0, 7.0, 0.5), InputError);
    EXPECT_THROW(RanzMarshall(1.0, 0.0, 1.0), InputError);
    try
    {
        particleConductance(&Gunn, {-1e-3, 0.5, 0.1, 1e-6, 0.6, 7.0});
        FAIL() << "negative diameter accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.keyword(), "diameter");
        EXPECT_EQ(e.value(), "-0.001");
    }
}

TEST(WallNusselt, seedFormAndAlternativeExponent)
{
    // Re_D = 1000 * 0.187 * 0.051 / 1e-3 = 9537 (seed's bed width as D), Pr = 7
    const double ReD = 1000.0 * 0.187 * 0.051 / 1e-3;
    const double Nu053 = wallNusselt(ReD, 7.0);
    const double Nu042 = wallNusselt(ReD, 7.0, {1.56, 0.42, 0.33});
    // by hand with logarithms: ln Nu = ln 1.56 + b ln Re + 0.33 ln 7
    EXPECT_NEAR(std::log(Nu053), std::log(1.56) + 0.53 * std::log(ReD) + 0.33 * std::log(7.0),
                1e-12);  // rounding only
    // the two exponents differ by Re^0.11 = 2.74 here: which one is used matters
    EXPECT_NEAR(Nu053 / Nu042, std::pow(ReD, 0.11), 1e-12 * Nu053);
    const double hw = wallHeatTransferCoefficient(1000.0, 0.187, 0.051, 1e-3, 0.6, 7.0);
    EXPECT_NEAR(hw, Nu053 * 0.6 / 0.051, 1e-12 * hw);
    EXPECT_THROW(wallHeatTransferCoefficient(1000.0, 0.187, -0.05, 1e-3, 0.6, 7.0), InputError);
    EXPECT_THROW(wallNusselt(100.0, 7.0, {1.56, -0.5, 0.33}), InputError);
}

// Lumped heating of one aluminium particle (d 1.5 mm, rho 2700, c_p 900) in water at a fixed
// 100 C, from 25 C, with Gunn at eps 0.75, Re 180, Pr 7. Biot = h d / (6 lambda_p) with
// lambda_p = 237 is about 1e-2 < 0.1, so the lumped model applies.
class LumpedHeating : public ::testing::Test
{
protected:
    const double d = 1.5e-3, rhoP = 2700.0, cp = 900.0, Tf = 373.15, T0 = 298.15;
    const double m = rhoP * pi * d * d * d / 6.0;
    const double G = particleConductance(&Gunn, {d, 0.75, 0.16, 1e-6, 0.6, 7.0});
    const double tau = m * cp / G;  // = rho_p c_p d / (6 h)

    double exact(double t) const { return Tf + (T0 - Tf) * std::exp(-t / tau); }
};

TEST_F(LumpedHeating, tauIsTheReferenceFormula)
{
    const double h = G / (pi * d * d);
    EXPECT_NEAR(tau, rhoP * cp * d / (6.0 * h), 1e-12 * tau);  // rounding only
    EXPECT_LT(h * d / (6.0 * 237.0), 0.1);                     // Biot: lumped model valid
}

TEST_F(LumpedHeating, exponentialIntegratorMatchesAnalytic)
{
    // T' = Tf + (T - Tf) exp(-G dt / (m c_p)): exact for a fixed Tf at any dt, so the only error
    // is rounding (1e-6 relative asked, ~1e-14 expected); also stable at dt = 5 tau
    for (double dtOverTau : {0.01, 0.5, 5.0})
    {
        const double dt = dtOverTau * tau;
        double T = T0;
        for (int n = 1; n <= 400; ++n)
        {
            T = Tf + (T - Tf) * std::exp(-G * dt / (m * cp));
            ASSERT_NEAR(T, exact(n * dt), 1e-6 * exact(n * dt)) << "dt/tau " << dtOverTau;
        }
    }
}

TEST_F(LumpedHeating, explicitEulerWithinItsKnownError)
{
    // Explicit Euler (the seed's eq. 14): T_n - Tf = (T0 - Tf)(1 - dt/tau)^n exactly, and its
    // error against exp(-n dt/tau) is, to first order in dt/tau,
    //     e_n = (T0 - Tf) (t/tau) (dt/tau)/2 exp(-t/tau)      (t = n dt).
    const double r = 0.01, dt = r * tau;
    double T = T0;
    for (int n = 1; n <= 300; ++n)
    {
        T += dt / (m * cp) * G * (Tf - T);
        // closed form of the scheme: rounding only (300 steps)
        ASSERT_NEAR(T - Tf, (T0 - Tf) * std::pow(1.0 - r, n), 1e-9 * std::abs(T0 - Tf));
        const double t = n * dt;
        const double e1 = (T0 - Tf) * (t / tau) * (r / 2.0) * std::exp(-t / tau);
        // the next order is O(r) relative to e1 (and O(t/tau * r)): 3 % covers r = 0.01, t = 3 tau
        ASSERT_NEAR(exact(t) - T, e1, 0.03 * std::abs(e1)) << "n = " << n;
    }
    // stability limit of explicit Euler: dt > 2 tau diverges, the exponential update does not
    double Te = T0;
    for (int n = 0; n < 20; ++n) Te += 2.5 * tau / (m * cp) * G * (Tf - Te);
    EXPECT_GT(std::abs(Te - Tf), std::abs(T0 - Tf));  // |1 - 2.5|^20 = 3e3 times the start
}
