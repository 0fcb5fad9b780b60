// Convective heat between the fluid and one particle over a CFD step, SI units. The Nusselt
// laws and h = Nu lambda_f / d are in exchange/convection.hpp; these turn h into what the
// coupling exchanges.
#pragma once

namespace thermalDEM {
namespace exchange {

// Prandtl number of the fluid  Pr = rho_f nu_f c_f / lambda_f                           [-]
// rho_f [kg/m3], nu_f [m2/s], c_f [J/(kg K)], lambda_f [W/(m K)], all > 0 (throws otherwise).
double prandtl(double rhoF, double nuF, double cpF, double lambdaF);

// Conductance of the sphere's surface  hS = h pi d^2                                   [W/K]
// (seed eq. 11, S = pi d^2). h [W/(m2 K)] >= 0, d [m] > 0.
double surfaceConductance(double h, double d);

// Conductance over a step dt [W/K] with which the exact solution of m c dT/dt = hS (T_f - T),
// T_f held fixed, exchanges heat:
//     G = m c (1 - exp(-hS dt/(m c))) / dt
// so that G (T_f - T) dt is what the particle gains over the step, at any dt (the lumped
// capacitance solution, e.g. Incropera & DeWitt, Fundamentals of Heat and Mass Transfer,
// ch. 5). hS [W/K] >= 0, mc = m c [J/K] > 0, dt [s] > 0. G -> hS as hS dt/(m c) -> 0;
// below 1e-8 hS itself is returned (equal to round-off).
double exponentialConductance(double hS, double mc, double dt);

// Heat rate into the particle  q = G (T_f - T)                                           [W]
// G [W/K] the conductance of the step (above), T_f, T [K].
double convectiveHeatRate(double G, double TFluid, double T);

} // namespace exchange
} // namespace thermalDEM
