// Homogeneous bed equilibrium of the seed's particles: balance residual, monotonicity, the
// classic numbers of the reference file (Ar, U_mf, U_t, Richardson-Zaki n), and the table of
// the docs (printed; exchange/README.md holds the printed values).
#include "dragModel.hpp"

#include "thermalDEM/exchange/equilibrium.hpp"

#include "thermalDEM/common/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace thermalDEM;
using namespace thermalDEM::exchange;
using thermalDEM::test::dragModel;

namespace {

// Seed Table 1: aluminium d = 1.5 mm, 2700 kg/m3; water 1000 kg/m3, 1e-3 Pa s; g = 9.81
const BedState seed{1.5e-3, 2700.0, 1000.0, 1e-3, 9.81};
const double velocities[] = {0.08, 0.12, 0.16, 0.187};
// The seed's law with its chi = 4.75, and the three laws the table compares.
const DragModel brownLawler = dragModel("BrownLawler");
const DragModel laws[] = {brownLawler, dragModel("DiFelice"), dragModel("WenYu")};

} // namespace

TEST(BedEquilibrium, referenceNumbers)
{
    // reference data sec. 3, printed to the digits shown: half a unit in the last one
    EXPECT_NEAR(archimedesNumber(seed), 56285.0, 0.5);
    EXPECT_NEAR(wenYuMinimumFluidisationVelocity(seed), 0.0166, 0.5e-4);
    const double Ut = terminalVelocity(brownLawler, seed);
    EXPECT_NEAR(Ut, 0.2272, 0.5e-4);
    const double Ret = seed.rhoF * Ut * seed.d / seed.muF;
    EXPECT_NEAR(Ret, 340.8, 0.05);
    EXPECT_NEAR(richardsonZakiExponent(Ret), 2.48, 0.005);
    // R-Z regimes: the exponent is 4.65 in Stokes flow and 2.39 in Newton's
    EXPECT_NEAR(richardsonZakiExponent(0.1), 4.65, 1e-15);
    EXPECT_NEAR(richardsonZakiExponent(1e4), 2.39, 1e-15);
}

TEST(BedEquilibrium, balanceHoldsAndVoidageRisesWithVelocity)
{
    for (BedBuoyancy b : {BedBuoyancy::Archimedes, BedBuoyancy::PressureGradient})
    {
        for (const DragModel& law : laws)
        {
            double previous = 0.0;
            for (double U : velocities)
            {
                const double eps = equilibriumVoidFraction(law, seed, U, b);
                // the bisection stops at 1e-12 in eps; the residual's slope is O(10): 1e-9
                EXPECT_NEAR(bedBalanceResidual(law, seed, U, eps, b), 0.0, 1e-9);
                // a fluidised bed (U_mf = 0.0166 < U < U_t = 0.2272) lies between random close
                // packing and an empty column
                EXPECT_GT(eps, 0.4);
                EXPECT_LT(eps, 1.0);
                // more flow, more expansion (drag falls with eps at fixed U)
                EXPECT_GT(eps, previous);
                previous = eps;
            }
        }
    }
}

TEST(BedEquilibrium, pressureGradientBuoyancyExpandsTheBedMore)
{
    // with -V grad(p) the bed's pressure gradient carries part of each particle's net weight
    // (the fraction 1 - eps), so less drag is needed and the bed sits at a larger eps
    for (double U : velocities)
    {
        EXPECT_GT(equilibriumVoidFraction(brownLawler, seed, U,
                                          BedBuoyancy::PressureGradient),
                  equilibriumVoidFraction(brownLawler, seed, U,
                                          BedBuoyancy::Archimedes));
    }
}

TEST(BedEquilibrium, badInput)
{
    // at the terminal velocity there is no bed
    EXPECT_THROW(equilibriumVoidFraction(brownLawler, seed, 0.25), InputError);
    try
    {
        equilibriumVoidFraction(brownLawler, {1.5e-3, 900.0, 1000.0, 1e-3}, 0.1);
        FAIL() << "a floating particle accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.keyword(), "rhoParticle");
        EXPECT_EQ(e.value(), "900");
    }
    EXPECT_THROW(equilibriumVoidFraction(brownLawler, seed, -0.1), InputError);
    EXPECT_THROW(richardsonZakiVoidFraction(0.3, 0.2272, 2.48), InputError);
}

// The docs' table (exchange/README.md): eps for the seed's particles, all drag laws with both
// buoyancy treatments, beside Richardson-Zaki (d/D -> 0, n from Re_t of BrownLawler).
TEST(BedEquilibrium, printTable)
{
    const double Ut = terminalVelocity(brownLawler, seed);
    const double n = richardsonZakiExponent(seed.rhoF * Ut * seed.d / seed.muF);
    std::printf("U_t = %.4f m/s, n = %.3f, U_mf(Wen-Yu) = %.4f m/s\n", Ut, n,
                wenYuMinimumFluidisationVelocity(seed));
    std::printf("| U [m/s] | BrownLawler, -V grad p | BrownLawler, Archimedes | DiFelice, -V grad p "
                "| DiFelice, Archimedes | WenYu, -V grad p | WenYu, Archimedes | Richardson-Zaki |\n");
    for (double U : velocities)
    {
        std::printf("| %.3f |", U);
        for (const DragModel& law : laws)
        {
            for (BedBuoyancy b : {BedBuoyancy::PressureGradient, BedBuoyancy::Archimedes})
            {
                std::printf(" %.4f |", equilibriumVoidFraction(law, seed, U, b));
            }
        }
        const double rz = richardsonZakiVoidFraction(U, Ut, n);
        std::printf(" %.4f |\n", rz);
        // Richardson-Zaki is the empirical reference: also a fluidised bed, 0.4 < eps < 1
        EXPECT_GT(rz, 0.4);
        EXPECT_LT(rz, 1.0);
    }
}

// With Brown-Lawler drag the balance has a closed form: in a bed at rest the interstitial slip
// is U/eps, so Re_p = eps d (U/eps) / nu = U d / nu does not depend on eps, and the seed's eq. 7
// F = C_D/8 pi rho_f d^2 U^2 eps^(-chi) against eps^k (rho_p - rho_f) pi/6 d^3 g (k = 1 with
// -V grad p, 0 with Archimedes) gives
//     eps^(chi + k) = 3 C_D rho_f U^2 / (4 (rho_p - rho_f) d g)
// C_D written out here from Brown & Lawler (2003), eq. 19. Tolerance 1e-9: the bisection
// stops at 1e-12 in eps.
TEST(BedEquilibrium, closedFormOfTheSeedsDrag)
{
    const double chi = 4.75;
    for (double U : velocities)
    {
        const double Re = seed.rhoF * U * seed.d / seed.muF;
        const double CD = 24.0 / Re * (1.0 + 0.150 * std::pow(Re, 0.681)) + 0.407 / (1.0 + 8710.0 / Re);
        const double rhs = 3.0 * CD * seed.rhoF * U * U / (4.0 * (seed.rhoP - seed.rhoF) * seed.d * seed.g);
        EXPECT_NEAR(equilibriumVoidFraction(brownLawler, seed, U,
                                            BedBuoyancy::PressureGradient),
                    std::pow(rhs, 1.0 / (chi + 1.0)), 1e-9) << "U " << U;
        EXPECT_NEAR(equilibriumVoidFraction(brownLawler, seed, U,
                                            BedBuoyancy::Archimedes),
                    std::pow(rhs, 1.0 / chi), 1e-9) << "U " << U;
    }
}

// Richardson & Zaki (1954) with their published exponent n(Re_t) is the empirical bed-expansion
// law. The seed's drag lies above it by at most 0.092 in eps at these velocities (exchange/
// README.md explains the gap by the slope of C_D), so every law with either buoyancy stays within
// 0.1 of it; a void fraction off by a factor (or a sign in a law's exponent) leaves that band.
TEST(BedEquilibrium, withinRichardsonZakiBand)
{
    const double Ut = terminalVelocity(brownLawler, seed);
    const double n = richardsonZakiExponent(seed.rhoF * Ut * seed.d / seed.muF);
    for (double U : velocities)
    {
        const double rz = richardsonZakiVoidFraction(U, Ut, n);
        for (const DragModel& law : laws)
        {
            for (BedBuoyancy b : {BedBuoyancy::PressureGradient, BedBuoyancy::Archimedes})
            {
                EXPECT_NEAR(equilibriumVoidFraction(law, seed, U, b), rz, 0.1)
                    << "U " << U;
            }
        }
    }
    // Richardson-Zaki itself, by hand: U = U_t eps^n with U_t 0.2272, n 2.484 at U = 0.12:
    // eps = (0.12 / 0.2272)^(1/2.484) = 0.7734 (the docs' table: 0.7733 with n unrounded), half a unit in the 4th digit
    EXPECT_NEAR(richardsonZakiVoidFraction(0.12, 0.2272, 2.484), 0.7734, 0.5e-4);
}
