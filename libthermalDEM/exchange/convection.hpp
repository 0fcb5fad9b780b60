// Fluid-particle convective heat transfer (seed eqs. 11-12), per particle.
//
//     Phi = h S (T_f - T_p)  [W],   h = Nu lambda_f / d,   S = pi d^2
//
// The laws return Nu; particleConductance() returns the conductance G = h S [W/K], which is
// what the DEM side needs to integrate dT_p/dt = G (T_f - T_p) / (m c_p) stably (the exact
// exponential update over a step uses G, not the heat rate). Same velocity convention as the
// drag (exchange/drag.hpp): Re_p = eps d |u_f - u_p| / nu_f with u_f interstitial, i.e. the
// Reynolds number of the superficial slip, which is the Re Gunn's correlation is fitted with.
#pragma once

#include "thermalDEM/common/selector.hpp"

namespace thermalDEM {
namespace exchange {

// Gunn (1978), Int. J. Heat Mass Transfer 21:467-476 (seed eq. 12):
//     Nu = (7 - 10 eps + 5 eps^2)(1 + 0.7 Re^0.2 Pr^(1/3))
//        + (1.33 - 2.4 eps + 1.2 eps^2) Re^0.7 Pr^(1/3)                                  [-]
// Valid 0.35 <= eps <= 1, Re < 1e5 (Re = Re_p above). Evaluated (not refused) for eps < 0.35,
// which a local REV void fraction can reach. Re -> 0: Nu -> 7 - 10 eps + 5 eps^2 (2 at eps = 1).
// The seed prints Pr^0.33; we use Gunn's exponent 1/3 (0.65 % apart at Pr = 7).
double Gunn(double Re, double Pr, double eps);

// Ranz & Marshall (1952), Chem. Eng. Prog. 48:141-146 and 173-180, single sphere:
//     Nu = 2 + 0.6 Re^(1/2) Pr^(1/3)                                                   [-]
// Valid for a single sphere, Re up to about 200 (their data); eps is not used.
double RanzMarshall(double Re, double Pr, double eps);

// The seed's law, the default of the "convectionModel" keyword.
constexpr const char* defaultConvectionModel = "Gunn";

// A Nusselt law, as selected by name.
using NusseltLaw = double (*)(double Re, double Pr, double eps);

// The Nusselt laws by name (keyword "convectionModel"): Gunn (default), RanzMarshall.
const Selector<NusseltLaw>& convectionLaws();
NusseltLaw selectConvection(const std::string& name);

// One particle in the fluid, SI units.
struct ConvectionInput
{
    double d;        // particle diameter [m], > 0
    double eps;      // local void fraction [-], 0 < eps <= 1
    double slip;     // |u_f - u_p|, interstitial fluid minus particle velocity [m/s], >= 0
    double nuF;      // fluid kinematic viscosity [m2/s], > 0
    double lambdaF;  // fluid thermal conductivity [W/(m K)], > 0
    double Pr;       // fluid Prandtl number c_f mu_f / lambda_f [-], > 0
};

// h = Nu lambda_f / d [W/(m2 K)]
double heatTransferCoefficient(double Nu, double lambdaF, double d);

// Conductance G = h S = Nu lambda_f pi d [W/K], Re_p = eps d slip / nu_f, Nu from law.
double particleConductance(NusseltLaw law, const ConvectionInput& in);

} // namespace exchange
} // namespace thermalDEM
