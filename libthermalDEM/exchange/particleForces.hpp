// Fluid forces on a particle other than drag: pressure gradient (carries buoyancy) and the
// optional added (virtual) mass. SI units; vectors as Vec3.
#pragma once

#include "thermalDEM/exchange/sphereGeometry.hpp"

namespace thermalDEM {
namespace exchange {

// Volume of a sphere of diameter d: pi d^3 / 6 [m3]
double sphereVolume(double d);

// Pressure-gradient force  F_p = -V_p grad(p)                                              [N]
// grad(p) is the fluid's pressure gradient at the particle [Pa/m] (the full gradient, not the
// modified p - rho g h of some solvers: if the solver's p excludes the hydrostatic part, add
// rho_f g back to its gradient before calling). In a fluid at rest grad(p) = rho_f g, so F_p =
// -rho_f V_p g is Archimedes' buoyancy: for aluminium in water, 1000/2700 = 37 % of the weight.
// In a fluidised bed grad(p) also carries the drag the bed exerts on the fluid; that part acts
// on every particle through this term (see exchange/equilibrium.hpp for what it does to the bed).
// Reference: Anderson & Jackson (1967); Zhou, Kuang, Chu & Yu (2010) J. Fluid Mech. 661:482.
Vec3 pressureGradientForce(double d, const Vec3& gradP);

// The full pressure gradient [Pa/m] from that of a kinematic pressure without the hydrostatic
// head, p_k = (p - rho_f g.x)/rho_f [m2/s2] (the solver's p):
//     grad p = rho_f (grad p_k + g)
// rho_f [kg/m3] > 0, g [m/s2]. In a fluid at rest grad p_k = 0 and grad p = rho_f g, whose
// pressureGradientForce() is Archimedes' buoyancy.
Vec3 fullPressureGradient(double rhoF, const Vec3& gradpKinematic, const Vec3& g);

// Added mass, OFF by default. With it, the particle is accelerated as if it carried a mass
//     m_a = C_a rho_f V_p                 (C_a = 0.5 for an isolated sphere)           [kg]
// and feels  F_a = m_a (Du_f/Dt - du_p/dt). Semi-implicit use: move the -m_a du_p/dt part to
// the left side, (m_p + m_a) du_p/dt = ... + m_a Du_f/Dt. For aluminium in water m_a/m_p =
// 0.5/2.7 = 19 %, which matters only while the particle accelerates (it does not change the
// terminal velocity nor the bed's equilibrium). Reference: Crowe, Schwarzkopf, Sommerfeld &
// Tsuji, Multiphase Flows with Droplets and Particles (2012).
struct AddedMass
{
    bool enabled = false;
    double Ca = 0.5;    // added-mass coefficient [-]
};

// m_a above [kg], 0 when disabled.
double addedMass(double d, double rhoF, const AddedMass& am = AddedMass());

// F_a = m_a (Du_f/Dt - du_p/dt) [N]; zero when disabled.
Vec3 addedMassForce(double d, double rhoF, const Vec3& DufDt, const Vec3& dupdt,
                      const AddedMass& am = AddedMass());

} // namespace exchange
} // namespace thermalDEM
