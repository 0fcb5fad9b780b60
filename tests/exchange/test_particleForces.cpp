// Pressure-gradient force (buoyancy) and the optional added mass.
#include "thermalDEM/exchange/drag.hpp"
#include "thermalDEM/exchange/particleForces.hpp"

#include "thermalDEM/common/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace thermalDEM;
using namespace thermalDEM::exchange;

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double d = 1.5e-3, rhoP = 2700.0, rhoF = 1000.0, nuF = 1e-6, g = 9.81;
}

TEST(PressureGradientForce, isMinusVolumeTimesGradient)
{
    const Vec3 gradP{120.0, -30.0, -rhoF * g - 5000.0};  // arbitrary gradient [Pa/m]
    const Vec3 F = pressureGradientForce(d, gradP);
    const double V = pi * d * d * d / 6.0;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(F[k], -V * gradP[k], 1e-15);  // rounding only
    EXPECT_THROW(pressureGradientForce(-d, gradP), InputError);
}

TEST(AddedMass, offByDefaultAndHalfTheDisplacedMassWhenOn)
{
    const Vec3 a{0.0, 0.0, 3.0}, b{0.0, 0.0, 1.0};
    EXPECT_EQ(addedMass(d, rhoF), 0.0);  // disabled: exactly zero
    EXPECT_EQ(addedMassForce(d, rhoF, a, b)[2], 0.0);
    const AddedMass on{true, 0.5};
    const double V = pi * d * d * d / 6.0;
    EXPECT_NEAR(addedMass(d, rhoF, on), 0.5 * rhoF * V, 1e-15 * rhoF * V);  // rounding only
    EXPECT_NEAR(addedMassForce(d, rhoF, a, b, on)[2], 0.5 * rhoF * V * 2.0, 1e-15);
    EXPECT_THROW(addedMass(d, rhoF, {true, -0.5}), InputError);
}

// Released from rest in still water, with added mass the sphere starts at
//     a0 = (rho_p - rho_f) g / (rho_p + C_a rho_f) = 1700 * 9.81 / 3200 = 5.21 m/s2
// instead of 6.18 m/s2, and reaches the same terminal velocity (added mass acts only while it
// accelerates). Integrated with (m + m_a) dv/dt = -(m - rho_f V) g - beta v, semi-implicit.
TEST(AddedMass, slowsTheStartNotTheTerminalVelocity)
{
    const double V = pi * d * d * d / 6.0, m = rhoP * V, W = (rhoP - rhoF) * V * g;
    auto settle = [&](const AddedMass& am, double& a0) {
        const double M = m + addedMass(d, rhoF, am);
        const double dt = 1e-5;
        double v = 0.0;
        for (int n = 0; n < 100000; ++n)
        {
            const double beta = BrownLawler({d, 1.0, std::abs(v), rhoF, nuF});
            const double vNew = (M * v - dt * W) / (M + dt * beta);
            if (n == 0) a0 = -(vNew - v) / dt;
            v = vNew;
        }
        return -v;
    };
    double a0off, a0on;
    const double Uoff = settle(AddedMass(), a0off);
    const double Uon = settle(AddedMass{true, 0.5}, a0on);
    // first step: the Stokes drag of the tiny first velocity 6e-5 m/s is < 1e-3 of the weight
    EXPECT_NEAR(a0off, (rhoP - rhoF) * g / rhoP, 1e-3 * a0off);
    EXPECT_NEAR(a0on, (rhoP - rhoF) * g / (rhoP + 0.5 * rhoF), 1e-3 * a0on);
    // both at steady state (40 relaxation times): the same balance, to rounding
    EXPECT_NEAR(Uon, Uoff, 1e-9);
}
