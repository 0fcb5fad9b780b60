// Homogeneous fluidised bed: equilibrium void fraction from a drag law, and the classic
// correlations it is compared with (Richardson-Zaki, Wen-Yu minimum fluidisation).
//
// In a homogeneous bed at rest on average (u_p = 0) fed with superficial velocity U, the
// interstitial velocity is u_f = U / eps, so the drag on one particle is beta(eps, U/eps) U/eps.
// What it has to balance depends on how buoyancy reaches the particle:
//
//  - Archimedes: the particle feels drag + hydrostatic buoyancy rho_f V g only:
//        beta U/eps = (rho_p - rho_f) V g
//  - PressureGradient: the particle feels drag + -V grad(p) with the bed's full pressure
//    gradient, and the fluid momentum equation carries eps grad(p) ("model A" of Zhou, Kuang, Chu
//    & Yu 2010, J. Fluid Mech. 661:482; CFDEMcoupling's modelType A). The bed's steady momentum
//    balance gives -dp/dz = rho_f g + (1 - eps) F_D / (eps V), and the particle's then gives
//        beta U/eps = eps (rho_p - rho_f) V g
//    This is what a coupled solver using exchange/particleForces.hpp's pressureGradientForce
//    with an eps grad(p) fluid equation reproduces.
//
// Which one the seed's chi = 4.75 was fitted with, the seed does not say; both are provided and
// the docs (exchange/README.md) tabulate both.
//
// The drag law is a bound model of dragModels() (exchange/drag.hpp), e.g.
//   const auto& m = dragModels();
//   equilibriumVoidFraction(m.select("BrownLawler")(m.read("BrownLawler", {})), bed, U);
#pragma once

#include "thermalDEM/exchange/drag.hpp"

namespace thermalDEM {
namespace exchange {

enum class BedBuoyancy { Archimedes, PressureGradient };

struct BedState
{
    double d;          // particle diameter [m]
    double rhoP;       // particle density [kg/m3], > rhoF
    double rhoF;       // fluid density [kg/m3]
    double muF;        // fluid dynamic viscosity [Pa s]
    double g = 9.81;   // gravitational acceleration [m/s2]
};

// Residual of the balance above at void fraction eps, divided by (rho_p - rho_f) V g [-]:
//     drag / ((rho_p - rho_f) V g) - (1 or eps). Zero at equilibrium.
double bedBalanceResidual(const DragModel& drag, const BedState& s, double U, double eps,
                          BedBuoyancy b = BedBuoyancy::PressureGradient);

// eps in (0, 1) at which the balance holds for superficial velocity U [m/s], by bisection to
// 1e-12 in eps. Throws InputError if U is at or above the terminal velocity (no bed: eps would
// be >= 1). Below U_mf the value is what a homogeneous bed would need; a real bed stays packed.
double equilibriumVoidFraction(const DragModel& drag, const BedState& s, double U,
                               BedBuoyancy b = BedBuoyancy::PressureGradient);

// Terminal velocity [m/s] of one particle in still unbounded fluid (eps = 1, drag + Archimedes
// balance weight), by bisection on the drag law. For the seed's particles with BrownLawler:
// 0.2272 m/s (reference data sec. 3).
double terminalVelocity(const DragModel& drag, const BedState& s);

// Archimedes number Ar = rho_f (rho_p - rho_f) g d^3 / mu_f^2 [-]
double archimedesNumber(const BedState& s);

// Wen & Yu (1966) minimum fluidisation: Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7,
// U_mf = Re_mf mu_f / (rho_f d) [m/s]. Valid for Re_mf up to about 1e3, spheres-like particles.
double wenYuMinimumFluidisationVelocity(const BedState& s);

// Richardson & Zaki (1954), Trans. Inst. Chem. Eng. 32:35-53: exponent n(Re_t, d/D) [-]
//   Re_t < 0.2: 4.65 + 19.5 d/D;  < 1: (4.35 + 17.5 d/D) Re_t^-0.03;
//   < 200: (4.45 + 18 d/D) Re_t^-0.1;  < 500: 4.45 Re_t^-0.1;  else 2.39.
// Re_t = rho_f U_t d / mu_f, dOverD = particle / column diameter (0 for an unbounded bed).
double richardsonZakiExponent(double Ret, double dOverD = 0.0);

// Richardson-Zaki void fraction for superficial velocity U: U = U_i eps^n,
// log10 U_i = log10 U_t - d/D, so eps = (U / U_i)^(1/n) [-]. Throws if U >= U_i.
double richardsonZakiVoidFraction(double U, double Ut, double n, double dOverD = 0.0);

} // namespace exchange
} // namespace thermalDEM
