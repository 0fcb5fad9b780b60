// Unit tests of the pure contact, conduction and stability laws.
#include "thermalDEM/dem/conduction.hpp"
#include "thermalDEM/dem/hertz.hpp"
#include "thermalDEM/dem/stability.hpp"
#include "thermalDEM/dem/walls.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace thermalDEM;

TEST(HertzLaws, effectivePropertiesOfEqualSpheres)
{
    // equal spheres: E* = E/(2(1-nu^2)), R* = R/2, m* = m/2 (exact algebra, round-off only)
    EXPECT_NEAR(effectiveModulus(7e10, 0.3, 7e10, 0.3), 7e10 / (2 * (1 - 0.09)), 1e-4);
    EXPECT_NEAR(effectiveModulus(7e10, 0.3, 0, 0.3), 7e10 / (1 - 0.09), 1e-4);   // rigid partner
    EXPECT_DOUBLE_EQ(effectiveRadius(0.01, 0.01), 0.005);
    EXPECT_DOUBLE_EQ(effectiveRadius(0.01, 0), 0.01);    // wall: R* = R
    EXPECT_DOUBLE_EQ(effectiveMass(2, 2), 1);
}

TEST(HertzLaws, forceStiffnessAndRadiusAreConsistent)
{
    const double Es = 3e10, Rs = 0.004, d = 2e-6;
    const double F = hertzForce(Es, Rs, d);
    // S_n = dF/d delta, checked by central difference (relative truncation error ~1e-8)
    const double h = 1e-10;
    const double dF = (hertzForce(Es, Rs, d + h) - hertzForce(Es, Rs, d - h)) / (2 * h);
    EXPECT_NEAR(hertzStiffness(Es, Rs, d) / dF, 1, 1e-6);
    // a = sqrt(R* delta) = (3 F R*/(4 E*))^(1/3): two forms of the same Hertz radius
    EXPECT_NEAR(contactRadius(Rs, d) / std::cbrt(3 * F * Rs / (4 * Es)), 1, 1e-12);
}

TEST(HertzLaws, impactNumbersOfTheReferenceTable)
{
    // test 1 glass row of verification-data.md (computed, 5 significant digits -> 1e-4)
    const double R = 0.01, m = 2800 * 4.0 / 3.0 * M_PI * R * R * R;
    const double Es = effectiveModulus(4.8e10, 0.2, 4.8e10, 0.2);
    const double Rs = effectiveRadius(R, R), ms = effectiveMass(m, m);
    EXPECT_NEAR(hertzMaxOverlap(ms, Es, Rs, 20) / 274.11e-6, 1, 1e-4);
    EXPECT_NEAR(hertzMaxForce(ms, Es, Rs, 20) / 10.697e3, 1, 1e-4);
    EXPECT_NEAR(hertzContactDuration(ms, Es, Rs, 20) / 40.34e-6, 1, 2e-4);
}

TEST(HertzLaws, tsujiDampingGivesInputRestitutionWithoutClipping)
{
    for (double e : {0.1, 0.3, 0.5, 0.7, 0.9})
    {
        // the Tsuji form is (to the integration error 1e-5) exact for the unclipped contact
        EXPECT_NEAR(realisedRestitution(-tsujiBeta(e), false), e, 1e-5);
    }
}

TEST(HertzLaws, clippingRaisesRestitutionUnlessCalibrated)
{
    // the uncalibrated clipped contact realises about 0.25 for an input of 0.1 (issue 3 text)
    EXPECT_NEAR(realisedRestitution(-tsujiBeta(0.1), true), 0.25, 0.01);
    for (double e : {0.1, 0.2, 0.5, 0.8, 0.95, 1.0})
    {
        // calibration by bisection to 1e-10 in e; the ODE integration error is ~1e-6
        EXPECT_NEAR(realisedRestitution(calibratedDampingRatio(e, true), true), e, 1e-6);
    }
}

TEST(ConductionLaws, batchelorOBrienConductance)
{
    EXPECT_DOUBLE_EQ(harmonicConductivity(237, 237), 237);
    EXPECT_NEAR(harmonicConductivity(1, 3), 1.5, 1e-15);
    EXPECT_DOUBLE_EQ(contactConductance(237, 1e-4), 2 * 237 * 1e-4);
}

TEST(ConductionLaws, correctionsAndTheirNames)
{
    const auto& s = conductionCorrections();
    EXPECT_EQ(s.names(), "(Morris ZhouYuZulli none)");
    EXPECT_THROW(s.select("zhou"), InputError);
    // E_sim/E_real = 1e-3: area factor (1e-3)^(1/5), area and time (1e-3)^(3/5)
    EXPECT_NEAR(conductanceCorrection(ConductionCorrection::ZhouYuZulli, 1, 1e3), std::pow(1e-3, 0.2), 1e-14);
    EXPECT_NEAR(conductanceCorrection(ConductionCorrection::Morris, 1, 1e3), std::pow(1e-3, 0.6), 1e-14);
    EXPECT_EQ(conductanceCorrection(ConductionCorrection::none, 1, 1e3), 1);
}

TEST(StabilityLaws, rayleighTimeStepOfTheSeedParticles)
{
    // seed particles, E = 69 GPa: the reference file quotes about 0.8 us (for d = 1.5 mm)
    EXPECT_NEAR(rayleighTimeStep(0.75e-3, 2700, 69e9, 0.35), 0.8e-6, 0.05e-6);
}

TEST(WallGeometry, closestPointOnTriangleRegions)
{
    const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
    auto near = [](Vec3 p, Vec3 q) { return norm(p - q) < 1e-14; };    // exact arithmetic here
    EXPECT_TRUE(near(closestPointOnTriangle({0.2, 0.2, 1}, a, b, c), {0.2, 0.2, 0}));     // face
    EXPECT_TRUE(near(closestPointOnTriangle({-1, -1, 0.5}, a, b, c), a));                  // vertex
    EXPECT_TRUE(near(closestPointOnTriangle({0.5, -2, 0}, a, b, c), {0.5, 0, 0}));         // edge ab
    EXPECT_TRUE(near(closestPointOnTriangle({1, 1, 0}, a, b, c), {0.5, 0.5, 0}));          // edge bc
}
