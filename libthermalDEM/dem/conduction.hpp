// Contact conduction between touching bodies, seed paper eq. 10 (Batchelor & O'Brien 1977):
//   H = 2 lambda_h a,  lambda_h = 2 lambda_i lambda_j / (lambda_i + lambda_j),  a = Hertz radius
// Valid for contact radius << particle radius, Biot number of the particle small, no
// interstitial-fluid path. Units: H [W/K], lambda [W/(m K)], a [m].
//
// A softened modulus (E*_sim < E*_real) inflates a and the contact time. Corrections, by name:
//   none         a as simulated.
//   ZhouYuZulli  a scaled by (E*_sim/E*_real)^(1/5) (Zhou, Yu & Zulli 2010, AIChE J 56:2453):
//                corrects the contact area of an impact; the longer contact time remains, so
//                heat per impact is still high by (E_real/E_sim)^(2/5). In a static bed (enduring
//                contacts, no contact-time error) it is the better choice; note that at fixed
//                load a scales as E*^(-1/3), so it under-corrects there by (E_sim/E_real)^(2/15).
//   Morris       H scaled by (E*_sim/E*_real)^(3/5) (Morris, Pannala, Ma & Hrenya 2016, AIChE J
//                62:4526): corrects area and duration together, so the heat of one collision
//                is the real one. Suits colliding (fluidised) particles; in a static bed it
//                under-predicts the conductance.
#pragma once

#include "thermalDEM/common/selector.hpp"

#include <string>

namespace thermalDEM {

enum class ConductionCorrection { none, ZhouYuZulli, Morris };

// Selector for the names above ("none", "ZhouYuZulli", "Morris").
const Selector<ConductionCorrection>& conductionCorrections();

// Harmonic mean conductivity [W/(m K)].
double harmonicConductivity(double li, double lj);

// H = 2 lambda_h a [W/K]; with a correction, pass lambda_h times conductanceCorrection().
inline double contactConductance(double lambdaH, double a)
{
    return 2 * lambdaH * a;
}

// Factor multiplying H for the selected correction, given E*_sim and E*_real [Pa].
double conductanceCorrection(ConductionCorrection c, double EstarSim, double EstarReal);

} // namespace thermalDEM
