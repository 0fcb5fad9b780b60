// The drag and heat-transfer laws the coupling runs, against published or analytic numbers:
// Stokes' drag in the creeping limit, the standard drag curve as Clift, Grace & Weber (1978)
// tabulate it, Di Felice's (1994) voidage function, Ergun's (1952) packed-bed pressure drop,
// the conduction limit Nu = 2 and the reference values of Gunn, Ranz-Marshall and the wall
// Nusselt number. Sources: docs/references.md.
#include "dragModel.hpp"

#include "thermalDEM/exchange/convection.hpp"
#include "thermalDEM/exchange/drag.hpp"
#include "thermalDEM/exchange/wallConvection.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace thermalDEM::exchange;
using thermalDEM::test::dragModel;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double d = 1.5e-3, rhoF = 1000.0, muF = 1e-3, nuF = muF / rhoF;

// Clift, Grace & Weber (1978), Bubbles, Drops and Particles, Table 5.2: their recommended
// fit of the standard drag curve for a rigid sphere (w = log10 Re), accurate to a few percent
// of the measured data. An independent published curve, not the laws under test.
double cliftStandardCD(double Re)
{
    const double w = std::log10(Re);
    if (Re <= 20.0) return 24.0 / Re * (1.0 + 0.1315 * std::pow(Re, 0.82 - 0.05 * w));
    if (Re <= 260.0) return 24.0 / Re * (1.0 + 0.1935 * std::pow(Re, 0.6305));
    if (Re <= 1.5e3) return std::pow(10.0, 1.6435 - 1.1242 * w + 0.1558 * w * w);
    return std::pow(10.0, -2.4571 + 2.5558 * w - 0.9295 * w * w + 0.1049 * w * w * w);
}

// Slip giving particle Reynolds number Re at void fraction eps.
double slipFor(double Re, double eps)
{
    return Re * nuF / (eps * d);
}

const char* lawNames[] = {"BrownLawler", "DiFelice", "WenYu", "Gidaspow"};
const DragModel laws[] = {dragModel(lawNames[0]), dragModel(lawNames[1]), dragModel(lawNames[2]),
                          dragModel(lawNames[3])};

} // namespace

// Stokes (1851): F = 3 pi mu d w for a single sphere in creeping flow, so beta -> 3 pi mu d at
// eps = 1. Brown-Lawler and Schiller-Naumann (WenYu, Gidaspow above 0.8) reach it exactly;
// Dallavalle's C_D = (0.63 + 4.8/sqrt(Re))^2 reaches 4.8^2 = 23.04 instead of 24 (Di Felice
// 1994 uses it knowingly). At Re = 1e-8 the next terms are below 1e-5 relative.
TEST(PublishedDrag, stokesLimitOfEveryLaw)
{
    const double stokes = 3.0 * pi * muF * d;
    const DragInput in{d, 1.0, slipFor(1e-8, 1.0), rhoF, nuF};
    EXPECT_NEAR(BrownLawler(in) / stokes, 1.0, 1e-5);
    EXPECT_NEAR(WenYu(in) / stokes, 1.0, 1e-5);
    EXPECT_NEAR(Gidaspow(in) / stokes, 1.0, 1e-5);
    EXPECT_NEAR(DiFelice(in) / stokes, 23.04 / 24.0, 1e-4);
}

// Brown & Lawler fitted their correlation to 480 corrected data points; Clift et al.'s curve is
// a fit of the same kind of data. The two agree to 3.1 % (at Re = 10) over 0.1 <= Re <= 1e4;
// tolerance 4 %. Schiller-Naumann: Clift et al. give its deviation from the curve as within
// about +-5 % for Re < 800; tolerance 5 %.
TEST(PublishedDrag, standardDragCurve)
{
    for (double Re : {0.1, 1.0, 10.0, 100.0, 340.8, 1e3, 1e4})
    {
        EXPECT_NEAR(brownLawlerCD(Re) / cliftStandardCD(Re), 1.0, 0.04) << "Re " << Re;
    }
    for (double Re : {0.1, 1.0, 10.0, 100.0})
    {
        EXPECT_NEAR(schillerNaumannCD(Re) / cliftStandardCD(Re), 1.0, 0.05) << "Re " << Re;
    }
    // Newton's regime: C_D is flat at 0.44 in Schiller-Naumann (as Wen & Yu use it)
    EXPECT_EQ(schillerNaumannCD(5e3), 0.44);
}

// Di Felice (1994): F = F_single(superficial slip) eps^(-chi). At fixed superficial slip the
// Reynolds number and C_D do not change, so F(eps)/F(1) = eps^(-chi) exactly, with chi = 4.75
// for BrownLawler (seed), chi(Re) for DiFelice, 3.65 for WenYu (Gidaspow 1994, eq. 5.46).
TEST(PublishedDrag, voidageFunctionAtFixedSuperficialSlip)
{
    const double Re = 150.0;
    for (double eps : {0.5, 0.7, 0.9})
    {
        const DragInput single{d, 1.0, slipFor(Re, 1.0), rhoF, nuF};
        const DragInput bed{d, eps, slipFor(Re, eps), rhoF, nuF};
        auto force = [](const DragModel& law, const DragInput& in) { return law(in) * in.slip; };
        const double chi[] = {4.75, diFeliceChi(Re), 3.65};
        for (int k = 0; k < 3; ++k)
        {
            // rounding only
            EXPECT_NEAR(force(laws[k], bed) / force(laws[k], single) / std::pow(eps, -chi[k]), 1.0,
                        1e-12) << lawNames[k] << " eps " << eps;
        }
    }
}

// Di Felice (1994), his Fig. 4 and eq. 5: the exponent is 3.7 at both ends of the Re range and
// dips to its minimum 3.7 - 0.65 = 3.05 at log10 Re = 1.5.
TEST(PublishedDrag, diFeliceExponentShape)
{
    EXPECT_NEAR(diFeliceChi(std::pow(10.0, 1.5)), 3.05, 1e-12);
    EXPECT_NEAR(diFeliceChi(1e-4), 3.7, 1e-4);  // exp(-15.1): 3e-7 below 3.7
    EXPECT_NEAR(diFeliceChi(1e7), 3.7, 1e-4);
    EXPECT_LT(diFeliceChi(10.0), 3.7);
    EXPECT_GT(diFeliceChi(10.0), 3.05);
}

// Ergun (1952): a fixed bed of the seed's spheres at eps 0.4, superficial U = 5 mm/s, water:
// -dp/dx = 150 (1-eps)^2 mu U/(eps^3 d^2) + 1.75 (1-eps) rho U^2/(eps^3 d)
//        = 150 * 0.36 * 1e-3 * 5e-3 / (0.064 * 2.25e-6) + 1.75 * 0.6 * 1e3 * 2.5e-5 / (0.064 * 1.5e-3)
//        = 1875.0 + 273.44 = 2148.4 Pa/m (by hand; tolerance 1e-4 for the rounding)
TEST(PublishedDrag, gidaspowDenseBedIsErgunsPressureDrop)
{
    const double eps = 0.4, U = 5e-3;
    const double beta = Gidaspow({d, eps, U / eps, rhoF, nuF});
    const double n = (1.0 - eps) / (pi / 6.0 * d * d * d);  // particles per m3
    EXPECT_NEAR(n * beta * (U / eps) / eps / 2148.4, 1.0, 1e-4);
}

// Heat transfer: Nu -> 2 in a stagnant unbounded fluid (steady conduction from a sphere) for the
// single-particle limits of both laws.
TEST(PublishedNusselt, conductionLimitIsTwo)
{
    EXPECT_NEAR(Gunn(0.0, 7.0, 1.0), 2.0, 1e-14);
    EXPECT_NEAR(RanzMarshall(0.0, 7.0, 1.0), 2.0, 1e-14);
}

// Reference data sec. 4 (values computed independently of this code, eps = 1, Pr = 0.71, and
// Gunn at the seed's conditions). Tolerance: half a unit of the last printed digit.
TEST(PublishedNusselt, referenceValues)
{
    const double Re[] = {1.0, 10.0, 100.0, 1000.0};
    const double gunn[] = {3.365, 4.561, 8.050, 21.57};
    const double ranz[] = {2.535, 3.693, 7.353, 18.93};
    for (int k = 0; k < 4; ++k)
    {
        const double half = k == 3 ? 0.005 : 0.0005;
        EXPECT_NEAR(Gunn(Re[k], 0.71, 1.0), gunn[k], half) << Re[k];
        EXPECT_NEAR(RanzMarshall(Re[k], 0.71, 1.0), ranz[k], half) << Re[k];
    }
    // a packed bed, eps = 0.4, Re = 100, Pr = 7 (water), by hand:
    // (7 - 4 + 0.8)(1 + 0.7 * 2.51189 * 1.91293) + (1.33 - 0.96 + 0.192) * 25.1189 * 1.91293
    // = 3.8 * 4.36354 + 0.562 * 48.0507 = 16.5815 + 27.0045 = 43.586
    EXPECT_NEAR(Gunn(100.0, 7.0, 0.4), 43.586, 0.001);
}

// The conductance the DEM integrates: G = Nu lambda_f pi d. Seed's particle in water, Gunn at
// eps 1, Re 100 with Pr 0.71 gives Nu 8.050 (above): G = 8.050 * 0.6 * pi * 1.5e-3 = 2.2761e-2 W/K.
TEST(PublishedNusselt, particleConductanceOfTheSeedParticle)
{
    const ConvectionInput in{d, 1.0, slipFor(100.0, 1.0), nuF, 0.6, 0.71};
    EXPECT_NEAR(particleConductance(&Gunn, in) / 2.2761e-2, 1.0, 1e-4);
    EXPECT_NEAR(heatTransferCoefficient(8.050, 0.6, d) / 3220.0, 1.0, 1e-12);
}

// Wall Nusselt number as the seed prints it (after Laguerre, Amara & Flick 2006):
// Nu_w = 1.56 Re_D^0.53 Pr^0.33. By hand at Re_D = 200, Pr = 7: 200^0.53 = 16.5785,
// 7^0.33 = 1.90056, Nu_w = 1.56 * 16.5785 * 1.90056 = 49.153; with the alternative exponent
// 0.42: 200^0.42 = 9.2562, Nu_w = 27.444. Tolerance 1e-4 for the rounding.
TEST(PublishedWallNusselt, seedAndAlternativeExponent)
{
    EXPECT_NEAR(wallNusselt(200.0, 7.0) / 49.153, 1.0, 1e-4);
    EXPECT_NEAR(wallNusselt(200.0, 7.0, {1.56, 0.42, 0.33}) / 27.444, 1.0, 1e-4);
    // h_w = Nu_w lambda_f / D with Re_D = rho U D / mu = 200: U = 200 mu / (rho D)
    const double D = 0.051, U = 200.0 * muF / (rhoF * D);
    EXPECT_NEAR(wallHeatTransferCoefficient(rhoF, U, D, muF, 0.6, 7.0) / (49.153 * 0.6 / D), 1.0, 1e-4);
}

// Each law's beta is F/(u_f - u_p) of Di Felice's form built from its published single-sphere
// C_D: BrownLawler from brownLawlerCD, DiFelice from Dallavalle's C_D and chi(Re), WenYu from
// Schiller-Naumann's (Newton's 0.44 above Re = 1000). The kernels evaluate C_D Re without the
// 0/0 at zero slip, so this guards those second forms. Rounding only: 1e-12.
TEST(PublishedDrag, betaIsDiFelicesFormOfEachPublishedCD)
{
    for (double Re : {0.5, 20.0, 150.0, 999.0, 5000.0})
    {
        for (double eps : {0.6, 1.0})
        {
            const DragInput in{d, eps, slipFor(Re, eps), rhoF, nuF};
            auto form = [&](double CD, double chi)
            { return pi / 8.0 * rhoF * d * d * std::pow(eps, 2.0 - chi) * CD * in.slip; };
            const double bl = form(brownLawlerCD(Re), 4.75);
            const double df = form(dallavalleCD(Re), diFeliceChi(Re));
            const double wy = form(schillerNaumannCD(Re), 3.65);
            EXPECT_NEAR(BrownLawler(in) / bl, 1.0, 1e-12) << "Re " << Re;
            EXPECT_NEAR(DiFelice(in) / df, 1.0, 1e-12) << "Re " << Re;
            EXPECT_NEAR(WenYu(in) / wy, 1.0, 1e-12) << "Re " << Re;
        }
    }
}

// Dallavalle's C_D = (0.63 + 4.8/sqrt(Re))^2: creeping limit C_D Re -> 4.8^2 = 23.04, Newton
// plateau 0.63^2 = 0.3969 (as Di Felice 1994 quotes it). Schiller & Naumann (1933): C_D Re =
// 24 (1 + 0.15 Re^0.687); at Re = 100 by hand 100^0.687 = 23.659, C_D = 0.24 * 4.5489 = 1.0917
// (tolerance 1e-4 for the rounding).
TEST(PublishedDrag, dallavalleAndSchillerNaumannByHand)
{
    EXPECT_NEAR(dallavalleCD(1e-10) * 1e-10, 23.04, 1e-3);
    EXPECT_NEAR(dallavalleCD(1e12), 0.3969, 1e-4);
    EXPECT_NEAR(schillerNaumannCD(100.0) / 1.0917, 1.0, 1e-4);
}
