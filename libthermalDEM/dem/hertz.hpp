// Hertz-Mindlin contact laws with restitution damping: small pure functions, SI units.
//
// References: Hertz (1882); Mindlin (1949); Tsuji, Tanaka & Ishida (1992) Powder Technol. 71:239
// for the damping form; formulas as collected in shared/reference/verification-data.md, 1-2.
// Validity: elastic spheres, small overlap (delta << R), quasi-static stress field
// (impact speed well below the elastic wave speed).
#pragma once

#include <cmath>

namespace thermalDEM {

// 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j  [Pa]; Ej <= 0 means a rigid partner.
double effectiveModulus(double Ei, double nui, double Ej, double nuj);

// 1/G* = 2(2 - nu_i)(1 + nu_i)/E_i + 2(2 - nu_j)(1 + nu_j)/E_j  [Pa]; Ej <= 0: rigid partner.
double effectiveShearModulus(double Ei, double nui, double Ej, double nuj);

// Harmonic combinations: 1/R* = 1/R_i + 1/R_j, m* likewise; Rj or mj <= 0 means infinite (wall).
double effectiveRadius(double Ri, double Rj);
double effectiveMass(double mi, double mj);

// Hertz contact radius a = sqrt(R* delta)  [m].
inline double contactRadius(double Rstar, double delta)
{
    return std::sqrt(Rstar * delta);
}

// Normal stiffness S_n = dF_n/d delta = 2 E* sqrt(R* delta)  [N/m].
inline double hertzStiffness(double Estar, double Rstar, double delta)
{
    return 2 * Estar * contactRadius(Rstar, delta);
}

// Hertz normal force F_n = 4/3 E* sqrt(R*) delta^(3/2) = 2/3 S_n delta  [N], delta >= 0 [m].
inline double hertzForce(double Estar, double Rstar, double delta)
{
    return (2.0 / 3.0) * hertzStiffness(Estar, Rstar, delta) * delta;
}

// Elastic energy of the Hertz spring 8/15 E* sqrt(R*) delta^(5/2)  [J], delta >= 0 [m].
inline double hertzElasticEnergy(double Estar, double Rstar, double delta)
{
    return 8.0 / 15.0 * Estar * contactRadius(Rstar, delta) * delta * delta;
}

// Mindlin tangential stiffness S_t = 8 G* sqrt(R* delta)  [N/m].
inline double mindlinStiffness(double Gstar, double Rstar, double delta)
{
    return 8 * Gstar * contactRadius(Rstar, delta);
}

// Tsuji damping ratio beta = ln(e)/sqrt(ln(e)^2 + pi^2)  [-], <= 0; e in (0, 1].
inline double tsujiBeta(double e)
{
    const double pi = 3.14159265358979323846;
    const double l = std::log(e);
    return l / std::sqrt(l * l + pi * pi);
}

// Damping coefficient gamma = 2 sqrt(5/6) |beta| sqrt(S m*)  [kg/s] (normal with S_n,
// tangential with S_t). |beta| is passed (>= 0).
inline double dampingCoefficient(double absBeta, double S, double mstar)
{
    return 2 * std::sqrt(5.0 / 6.0) * absBeta * std::sqrt(S * mstar);
}

// Elastic impact at normal approach speed v > 0 (verification-data.md section 1):
// delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), t_c = 2.943275 delta_max / v.
double hertzMaxOverlap(double mstar, double Estar, double Rstar, double v);
double hertzMaxForce(double mstar, double Estar, double Rstar, double v);
double hertzContactDuration(double mstar, double Estar, double Rstar, double v);

// Realised restitution of a binary Hertz impact with damping ratio |beta| (dimensionless ODE,
// independent of speed, size and stiffness for this damping form). clipped: the normal force is
// max(0, F) and the contact ends when the overlap returns to zero.
double realisedRestitution(double absBeta, bool clipped);

// |beta| such that realisedRestitution(|beta|, clipped) = e, by bisection (to 1e-10 in e).
// e in (0, 1]; e = 1 gives 0.
double calibratedDampingRatio(double e, bool clipped);

} // namespace thermalDEM
