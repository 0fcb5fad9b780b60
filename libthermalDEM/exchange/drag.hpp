// Fluid-particle drag laws (seed paper eqs. 7-8 and two alternatives), per particle.
//
// Every law returns the drag coefficient beta [kg/s] of one particle, defined by
//
//     F_D = beta (u_f - u_p)                                                     [N]
//
// so that the particle update (DEM side) and the fluid momentum equation (solver side) can both
// treat the drag semi-implicitly: beta depends on the slip only through C_D(Re_p).
//
// Velocity convention (the seed's text only calls u_f "the velocity of the fluid"; the form of
// its eqs. 7-8, which is Di Felice's 1994 form, decides): u_f is the INTERSTITIAL (intrinsic
// phase-averaged) fluid velocity, u_p the particle velocity, eps the local void fraction;
// eps u_f is the superficial velocity. Hence
//   - eps^2 |u_f - u_p| (u_f - u_p) in eq. 7 is |eps (u_f - u_p)| eps (u_f - u_p), the superficial
//     slip squared; reading u_f as superficial would double-count eps (the two readings differ by
//     eps^2 in F and by eps in Re_p);
//   - Re_p = eps d |u_f - u_p| / nu_f (eq. 8) is the Reynolds number of the superficial slip.
// The seed's inlet speed (0.187 m/s) is a superficial velocity; at the inlet, where eps = 1, the
// two coincide. A solver whose velocity field is superficial must divide it by eps before
// calling these functions.
//
// The voidage exponent: the seed writes eps^2 f(eps)^m with f(eps) = eps^(-m.n), "m.n = 4.75";
// we read this, as the reference data does, as the single factor eps^(-chi) with chi = 4.75.
//
// Buoyancy is NOT in beta: add the pressure-gradient force (exchange/particleForces.hpp).
#pragma once

#include "thermalDEM/common/selector.hpp"

#include <functional>
#include <string>
#include <vector>

namespace thermalDEM {
namespace exchange {

// State of one particle in the fluid, SI units.
struct DragInput
{
    double d;       // particle diameter [m], > 0
    double eps;     // local void fraction [-], 0 < eps <= 1
    double slip;    // |u_f - u_p|, interstitial fluid minus particle velocity [m/s], >= 0
    double rhoF;    // fluid density [kg/m3], > 0
    double nuF;     // fluid kinematic viscosity [m2/s], > 0
};

// Coefficients of the BrownLawler law, the only drag law with a coefficient.
struct BrownLawlerCoeffs
{
    double chi = 4.75;  // voidage exponent of the seed's eq. 7 [-]
    static const std::vector<CoefficientField<BrownLawlerCoeffs>>& fields();
};

// Re_p = eps d |u_f - u_p| / nu_f [-] (seed eq. 8). Throws InputError on bad input.
double particleReynolds(const DragInput& in);

// Brown & Lawler (2003), J. Environ. Eng. 129(3):222-231; valid Re < 2e5, written once as
// C_D Re, finite at Re = 0 (24 there), so that beta has no 0/0:
//     C_D Re = 24 (1 + 0.150 Re^0.681) + 0.407 Re^2 / (Re + 8710)                  [-]
double brownLawlerCDRe(double Re);

// The same law as C_D = (C_D Re)/Re = 24/Re (1 + 0.150 Re^0.681) + 0.407 / (1 + 8710/Re) [-],
// Re > 0.
double brownLawlerCD(double Re);

// Dallavalle's C_D as used by Di Felice (1994): C_D = (0.63 + 4.8 / sqrt(Re))^2   [-]
double dallavalleCD(double Re);

// Schiller-Naumann C_D as used by Wen & Yu: 24/Re (1 + 0.15 Re^0.687) for Re < 1000,
// 0.44 above                                                                      [-]
double schillerNaumannCD(double Re);

// Di Felice (1994) voidage exponent: chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2)  [-]
// (at Re = 0 the limit 3.7 is returned).
double diFeliceChi(double Re);

// Seed eqs. 7-8: Brown-Lawler C_D, Di Felice's form with a fixed exponent chi (default 4.75):
//     F = C_D/8 pi rho_f d^2 eps^2 |u_f - u_p| (u_f - u_p) eps^-chi
//     beta = pi/8 rho_f d nu_f eps^(1 - chi) (C_D Re_p)                            [kg/s]
// Valid: Re_p < 2e5 (C_D); chi = 4.75 is the seed's value (after Al-Arkawazi et al. 2018).
double BrownLawler(const DragInput& in, const BrownLawlerCoeffs& c = BrownLawlerCoeffs());

// Di Felice (1994), Int. J. Multiphase Flow 20(1):153-159: Dallavalle C_D and variable
// exponent chi(Re_p) above, same form as BrownLawler:
//     beta = pi/8 rho_f d^2 eps^(2 - chi) C_D |u_f - u_p|                          [kg/s]
// Valid: 1e-2 < Re_p < 1e4, 0.4 < eps <= 1 (the data Di Felice fitted). No coefficients.
double DiFelice(const DragInput& in);

// Wen & Yu (1966), Chem. Eng. Prog. Symp. Ser. 62:100-111, per particle (Gidaspow's beta
// per unit volume times V_p/(1 - eps)):
//     beta = pi/8 rho_f d^2 eps^(2 - 3.65) C_D |u_f - u_p|,  C_D Schiller-Naumann   [kg/s]
// Valid: dilute to moderately dense beds, eps > 0.8 by Gidaspow's usage. No coefficients.
double WenYu(const DragInput& in);

// The seed's law, the default of the "dragModel" keyword.
constexpr const char* defaultDragModel = "BrownLawler";

// Gidaspow (1994), Multiphase Flow and Fluidization, Academic Press, eqs. 5.46-5.48: Ergun's
// equation below eps = 0.8, WenYu above. The Ergun branch per particle (volume coefficient
// times V_p/(1 - eps)):
//     beta_V = 150 (1 - eps)^2 mu_f / (eps d^2) + 1.75 (1 - eps) rho_f |u_f - u_p| / d   [kg/(m3 s)]
//     beta   = beta_V V_p / (1 - eps)                                                   [kg/s]
// With the fluid carrying eps grad p (model A) a fixed bed then has Ergun's (1952) pressure
// drop exactly: -dp/dx = beta_V u/eps = 150 (1-eps)^2 mu U/(eps^3 d^2) + 1.75 (1-eps) rho U^2
// /(eps^3 d), U = eps u superficial. Valid: packed and dense beds, eps < 0.8 (Ergun's data
// 0.4-0.65). The step at eps = 0.8 is Gidaspow's. No coefficients.
double Gidaspow(const DragInput& in);

// A drag law with its coefficients bound: beta of one particle [kg/s].
using DragModel = std::function<double(const DragInput&)>;
using DragFactory = DragModel (*)(const CoefficientValues&);

// The drag models by name (keyword "dragModel"): BrownLawler, DiFelice, Gidaspow, WenYu, each
// with the description of its coefficients (read "<Model>Coeffs" by them):
//   const auto& s = dragModels();
//   DragModel beta = s.select(name)(s.read(name, {{"chi", 4.5}}));
const Selector<DragFactory>& dragModels();

} // namespace exchange
} // namespace thermalDEM
