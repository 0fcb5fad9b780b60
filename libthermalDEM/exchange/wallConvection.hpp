// Fluid-wall convective heat transfer of the column, as in the seed (after Laguerre, Amara &
// Flick 2006, as the seed cites it):
//
//     Nu_w = a Re_D^b Pr^c,   Re_D = rho_f u_f D / mu_f,   h_w = Nu_w lambda_f / D
//
// a = 1.56, c = 0.33; the exponent b is an input: 0.53 as the seed prints it (default), 0.42 as
// a third-party transcription of the same paper gives it (for 100 < Re_D < 400). Which one a
// case uses must be written in its dictionary. u_f is the column's mean (superficial) velocity,
// D the column (hydraulic) diameter. Validity: Laguerre's data, laminar to transitional
// Re_D of order 1e2 - 1e3; outside it this is an extrapolation.
#pragma once

namespace thermalDEM {
namespace exchange {

struct WallNusseltCoeffs
{
    double a = 1.56;   // prefactor [-]
    double b = 0.53;   // exponent of Re_D [-]; alternative 0.42
    double c = 0.33;   // exponent of Pr [-]
};

// Nu_w = a Re_D^b Pr^c [-]
double wallNusselt(double ReD, double Pr, const WallNusseltCoeffs& k = WallNusseltCoeffs());

// h_w = Nu_w lambda_f / D [W/(m2 K)] from the fluid state:
// rhoF [kg/m3], U [m/s] (|mean velocity|, >= 0), D [m], muF [Pa s], lambdaF [W/(m K)], Pr [-].
double wallHeatTransferCoefficient(double rhoF, double U, double D, double muF, double lambdaF,
                                   double Pr, const WallNusseltCoeffs& k = WallNusseltCoeffs());

} // namespace exchange
} // namespace thermalDEM
