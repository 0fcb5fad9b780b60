// Drag laws: C_D of Brown & Lawler against independently computed values, beta consistency,
// terminal velocity of the seed's aluminium sphere by integrating its equation of motion,
// selection by name and bad input.
#include "dragModel.hpp"

#include "thermalDEM/exchange/drag.hpp"
#include "thermalDEM/exchange/particleForces.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

using namespace thermalDEM;
using namespace thermalDEM::exchange;
using thermalDEM::test::dragModel;

namespace {

constexpr double pi = 3.14159265358979323846;

// Seed's particles (Table 1): aluminium d = 1.5 mm, 2700 kg/m3, in water 1000 kg/m3, 1e-3 Pa s.
constexpr double d = 1.5e-3, rhoP = 2700.0, rhoF = 1000.0, muF = 1e-3, nuF = muF / rhoF;
constexpr double g = 9.81;

} // namespace

// Expected values computed separately (python3, double precision) from
//     C_D = (24 + 3.6 Re^0.681) / Re + 0.407 Re / (Re + 8710),
// an algebraic rearrangement of Brown & Lawler's eq. 19; e.g. Re = 1 by hand:
// 24 + 3.6 = 27.6, plus 0.407/8711 = 4.672e-5, so 27.6000467.
TEST(BrownLawlerCD, matchesIndependentValues)
{
    const double Re[] = {0.1, 1.0, 10.0, 100.0, 1e3, 1e4};
    const double expected[] = {247.50417185188647, 27.600046722534724, 4.127507158211347,
                               1.0731388045508317, 0.4633838541431192, 0.41060957202975157};
    for (int k = 0; k < 6; ++k)
    {
        // 1e-12 relative: both are the same formula in double precision, differently arranged
        EXPECT_NEAR(brownLawlerCD(Re[k]), expected[k], 1e-12 * expected[k]) << "Re = " << Re[k];
        const double rearranged = (24.0 + 3.6 * std::pow(Re[k], 0.681)) / Re[k]
                                + 0.407 * Re[k] / (Re[k] + 8710.0);
        EXPECT_NEAR(brownLawlerCD(Re[k]), rearranged, 1e-12 * rearranged) << "Re = " << Re[k];
    }
}

TEST(BrownLawlerCD, stokesLimit)
{
    // Re -> 0: C_D Re -> 24 (Stokes); the 0.15 Re^0.681 term is 3e-4 at Re = 1e-6
    EXPECT_NEAR(brownLawlerCDRe(0.0), 24.0, 1e-12);
    EXPECT_NEAR(brownLawlerCD(1e-6) * 1e-6, 24.0, 24.0 * 1e-3);
}

TEST(BrownLawler, betaIsTheSeedsEq7)
{
    // F = C_D/8 pi rho d^2 eps^2 |w| w eps^-chi with w = u_f - u_p interstitial; beta = F/w
    const double eps = 0.7, w = 0.15, chi = 4.75;
    const double Re = eps * d * w / nuF;
    const double F = brownLawlerCD(Re) / 8.0 * pi * rhoF * d * d * eps * eps * w * w
                   * std::pow(eps, -chi);
    const double beta = BrownLawler({d, eps, w, rhoF, nuF}, {chi});
    // 1e-12 relative: same expression, rounding only
    EXPECT_NEAR(beta * w, F, 1e-12 * F);
    EXPECT_NEAR(particleReynolds({d, eps, w, rhoF, nuF}), Re, 1e-12 * Re);
}

TEST(BrownLawler, zeroSlipGivesStokesBeta)
{
    // w -> 0: beta -> 3 pi mu d eps^(1-chi) (Stokes drag with the voidage factor)
    const double eps = 0.8;
    const double stokes = 3.0 * pi * muF * d * std::pow(eps, 1.0 - 4.75);
    EXPECT_NEAR(BrownLawler({d, eps, 0.0, rhoF, nuF}), stokes, 1e-12 * stokes);
    EXPECT_NEAR(DiFelice({d, 1.0, 0.0, rhoF, nuF}), pi / 8 * rhoF * d * nuF * 4.8 * 4.8,
                1e-15);  // Dallavalle: C_D Re -> 4.8^2 = 23.04, not 24; exact expression
    EXPECT_NEAR(WenYu({d, 1.0, 0.0, rhoF, nuF}), 3.0 * pi * muF * d, 1e-15);  // Stokes exactly
}

TEST(DiFelice, exponentAndForm)
{
    // chi(Re = 10^1.5) = 3.7 - 0.65 exactly (the Gaussian's peak)
    EXPECT_NEAR(diFeliceChi(std::pow(10.0, 1.5)), 3.05, 1e-12);
    // far from the peak chi -> 3.7: at Re = 1e6 the Gaussian is exp(-10.125) = 4e-5
    EXPECT_NEAR(diFeliceChi(1e6), 3.7, 0.65 * 5e-5);
    const double eps = 0.6, w = 0.1, Re = eps * d * w / nuF;
    const double CD = std::pow(0.63 + 4.8 / std::sqrt(Re), 2);
    const double expected = pi / 8.0 * rhoF * d * d * std::pow(eps, 2.0 - diFeliceChi(Re)) * CD * w;
    EXPECT_NEAR(DiFelice({d, eps, w, rhoF, nuF}), expected, 1e-12 * expected);  // rounding only
}

TEST(WenYu, formAndCap)
{
    const double eps = 0.9, w = 0.05, Re = eps * d * w / nuF;
    const double CD = 24.0 / Re * (1.0 + 0.15 * std::pow(Re, 0.687));
    const double expected = pi / 8.0 * rhoF * d * d * std::pow(eps, -1.65) * CD * w;
    EXPECT_NEAR(WenYu({d, eps, w, rhoF, nuF}), expected, 1e-12 * expected);  // rounding only
    // above Re = 1000, C_D = 0.44
    const double w2 = 1.0, Re2 = d * w2 / nuF;  // 1500
    ASSERT_GT(Re2, 1000.0);
    EXPECT_NEAR(schillerNaumannCD(Re2), 0.44, 1e-15);
}

// Terminal velocity of the seed's sphere settling in still water: integrate
//     m dv/dt = -(m - rho_f V) g + beta(|v|) (0 - v)
// (weight, buoyancy = the pressure-gradient force of water at rest, drag) with a semi-implicit
// step v' = (m v - dt W') / (m + dt beta(v)), dt = 1e-5 s, for 1 s (about 40 relaxation times
// U_t/g = 0.023 s), from rest. Expected 0.2272 m/s (reference data sec. 3, with g = 9.81).
TEST(BrownLawler, terminalVelocityByIntegration)
{
    const double V = sphereVolume(d), m = rhoP * V;
    const Vec3 gradPWaterAtRest{0.0, 0.0, -rhoF * g};  // dp/dz = -rho g
    const double Fp = pressureGradientForce(d, gradPWaterAtRest)[2];
    // buoyancy is 37 % of the weight: rho_f/rho_p = 0.3704 exactly
    EXPECT_NEAR(Fp / (m * g), rhoF / rhoP, 1e-12);
    double v = 0.0;
    const double dt = 1e-5;
    for (int n = 0; n < 100000; ++n)
    {
        const double beta = BrownLawler({d, 1.0, std::abs(v), rhoF, nuF});
        v = (m * v + dt * (-m * g + Fp)) / (m + dt * beta);
    }
    // 0.5 %: the brief's tolerance; the reference 0.2272 is rounded to 4 digits (0.02 %) and the
    // steady state of the semi-implicit step is the exact balance, so the time step adds nothing
    EXPECT_NEAR(-v, 0.2272, 0.005 * 0.2272);
    std::printf("terminal velocity by integration: %.5f m/s, Re_t = %.1f, C_D = %.4f\n", -v,
                -v * d / nuF, brownLawlerCD(-v * d / nuF));
}

// The model selected by a name is that law: the same beta, exactly, at a dense and a dilute
// state (a bound model is a std::function, so its identity cannot be compared).
TEST(DragSelection, byNameAndUnknownName)
{
    for (const DragInput& in : {DragInput{d, 0.45, 0.02, rhoF, nuF}, DragInput{d, 0.9, 0.2, rhoF, nuF}})
    {
        EXPECT_EQ(dragModel("BrownLawler")(in), BrownLawler(in));
        EXPECT_EQ(dragModel("DiFelice")(in), DiFelice(in));
        EXPECT_EQ(dragModel("WenYu")(in), WenYu(in));
        EXPECT_EQ(dragModel(defaultDragModel)(in), BrownLawler(in));  // the seed's law by default
    }
    try
    {
        dragModels().select("Ergun");
        FAIL() << "unknown drag law accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.keyword(), "dragModel");
        EXPECT_EQ(e.value(), "Ergun");
        EXPECT_EQ(e.valid(), "one of (BrownLawler DiFelice Gidaspow WenYu)");
    }
}

namespace {

void expectInputError(const DragInput& in, const std::string& keyword, const std::string& value)
{
    for (const char* name : {"BrownLawler", "DiFelice", "WenYu"})
    {
        const DragModel law = dragModel(name);
        try
        {
            law(in);
            ADD_FAILURE() << "bad " << keyword << " accepted";
        }
        catch (const InputError& e)
        {
            EXPECT_EQ(e.keyword(), keyword);
            EXPECT_EQ(e.value(), value);
            EXPECT_NE(std::string(e.what()).find(keyword), std::string::npos);
        }
    }
}

} // namespace

TEST(DragInputErrors, nameKeywordAndValue)
{
    expectInputError({d, 0.0, 0.1, rhoF, nuF}, "voidFraction", "0");
    expectInputError({d, 1.2, 0.1, rhoF, nuF}, "voidFraction", "1.2");
    expectInputError({d, -0.5, 0.1, rhoF, nuF}, "voidFraction", "-0.5");
    expectInputError({-1e-3, 0.5, 0.1, rhoF, nuF}, "diameter", "-0.001");
    expectInputError({d, 0.5, -0.1, rhoF, nuF}, "slipVelocity", "-0.1");
    expectInputError({d, 0.5, 0.1, 0.0, nuF}, "rhoFluid", "0");
    expectInputError({d, 0.5, 0.1, rhoF, -1e-6}, "nuFluid", "-1e-06");
    EXPECT_THROW(brownLawlerCD(0.0), InputError);   // C_D is infinite at Re = 0
    EXPECT_THROW(brownLawlerCD(-1.0), InputError);
    EXPECT_THROW(BrownLawler({d, 0.5, 0.1, rhoF, nuF}, {-1.0}), InputError);  // chi < 0
}

// Gidaspow's dense branch is Ergun's equation: n beta u / eps over a fixed bed (model A) must
// give Ergun's pressure gradient, here at eps = 0.45, U = 0.01 m/s, to rounding (1e-12).
TEST(Gidaspow, denseBranchIsErgun)
{
    const double d = 1.5e-3, rhoF = 1000.0, nuF = 1e-6, muF = rhoF * nuF, eps = 0.45, U = 0.01;
    const double u = U / eps;   // interstitial slip of a fixed bed
    const double beta = Gidaspow({d, eps, u, rhoF, nuF});
    const double n = (1.0 - eps) / (pi / 6.0 * d * d * d);   // particles per m3
    const double dpdx = n * beta * u / eps;
    const double ergun = 150.0 * (1 - eps) * (1 - eps) * muF * U / (eps * eps * eps * d * d)
                       + 1.75 * (1 - eps) * rhoF * U * U / (eps * eps * eps * d);
    EXPECT_NEAR(dpdx, ergun, 1e-12 * ergun);
}

// Above eps = 0.8 Gidaspow is Wen & Yu's law, identically.
TEST(Gidaspow, diluteBranchIsWenYu)
{
    const double d = 1.5e-3, rhoF = 1000.0, nuF = 1e-6;
    for (double eps : {0.8, 0.9, 1.0})
    {
        EXPECT_EQ(Gidaspow({d, eps, 0.05, rhoF, nuF}), WenYu({d, eps, 0.05, rhoF, nuF}));
    }
}

// The registry binds each model's own coefficients; the bound model is the law itself.
TEST(DragSelection, modelsBindTheirOwnCoefficients)
{
    const DragInput in{2e-3, 0.6, 0.05, 1000.0, 1e-6};
    const auto& s = dragModels();
    EXPECT_EQ(s.names(), "(BrownLawler DiFelice Gidaspow WenYu)");
    ASSERT_EQ(s.coefficients("BrownLawler").size(), 1u);
    EXPECT_EQ(s.coefficients("BrownLawler")[0].name, "chi");
    EXPECT_EQ(s.coefficients("BrownLawler")[0].defaultValue, 4.75);
    EXPECT_TRUE(s.coefficients("DiFelice").empty());
    const DragModel byDefault = s.select("BrownLawler")(s.read("BrownLawler", {}));
    EXPECT_EQ(byDefault(in), BrownLawler(in));
    const DragModel chi4 = s.select("BrownLawler")(s.read("BrownLawler", {{"chi", 4.0}}));
    EXPECT_EQ(chi4(in), BrownLawler(in, {4.0}));
    EXPECT_NE(chi4(in), byDefault(in));
    using Law = double (*)(const DragInput&);
    for (const auto& [name, law] : {std::pair<const char*, Law>{"DiFelice", &DiFelice},
                                    {"WenYu", &WenYu}, {"Gidaspow", &Gidaspow}})
    {
        const DragModel m = s.select(name)(s.read(name, {}));
        EXPECT_EQ(m(in), law(in)) << name;
        EXPECT_THROW(s.read(name, {{"chi", 4.0}}), InputError) << name;  // not its coefficient
    }
    EXPECT_THROW(s.select("brownLawler"), InputError);
}
