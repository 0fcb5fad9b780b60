// Stability advisor: the time scales that bound an explicit DEM step, and the check that refuses
// a step above them.
//
//   Rayleigh time step   t_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = E/(2(1+nu))
//                        (Li, Xu & Thornton 2005, Powder Technol. 160:219) [s]
//   Hertz contact time   t_c = 2.943275 delta_max / v at the largest expected impact speed v [s]
//   thermal, explicit    m c_p / (sum H + h S)  (forward Euler limit is 2x this; 1x kept) [s]
//   drag relaxation      m / beta (reported; the exponential drag update is stable for any) [s]
//
// The DEM step must satisfy dt <= rayleighFraction t_R and dt <= t_c / contactSteps (20: the
// elastic impact's energy to 1e-3); with the explicit temperature integrator also dt <= thermal
// limit. Otherwise System::initialise() throws InputError naming the limit, its value and the
// remedies, unless the caller opted out. The mechanical limit reported (dtMechanical, and
// dtLimit, the step a caller asking for the largest accepted step gets) also holds the
// restitution promise: dt <= t_c / restitutionContactSteps(e) for each contact kind, so that
// a damped impact realises its e to 1e-3; a dt between that and the refusal is accepted with a
// logged warning.
#pragma once

#include "thermalDEM/dem/integrator.hpp"
#include "thermalDEM/dem/material.hpp"
#include "thermalDEM/dem/pairTable.hpp"
#include "thermalDEM/dem/particles.hpp"
#include "thermalDEM/dem/settings.hpp"

#include <functional>
#include <string>
#include <vector>

namespace thermalDEM {

double rayleighTimeStep(double R, double rho, double E, double nu);

// Steps per Hertz contact time t_c (at the largest expected impact speed) with which velocity
// Verlet realises the restitution e of a head-on Hertz-Tsuji impact to |e_real - e| <= 1e-3,
// pair and wall, any phase of the first touch [-]. Measured (tutorials/stabilityMap,
// restitution experiment; the damped Hertz impact is self-similar, so the count depends on e
// alone), 10 % added, never below 20 (the elastic contact's energy to 1e-3), linear in e
// between the measured nodes; e <= 0.2 takes the largest count (301). e in (0, 1]; measured
// down to e = 0.02.
double restitutionContactSteps(double e);

struct StabilityReport
{
    double dt = 0;
    double rayleigh = 0;            // smallest t_R over particles [s]
    double impactSpeed = 0;         // largest expected impact speed used [m/s]
    double contactDuration = 0;     // shortest Hertz contact time at that speed [s]
    double thermalExplicit = 0;     // smallest m c_p / (sum H + hS) over particles [s] (inf if none)
    double thermalConduction = 0;   // smallest m c_p / sum H (the part left explicit) [s]
    double dragRelaxation = 0;      // smallest m / beta [s] (inf without drag)
    double dtMechanical = 0;        // min(rayleighFraction t_R, min over contact kinds of
                                    //     t_c / restitutionContactSteps(e)) [s]
    double dtRefused = 0;           // min(rayleighFraction t_R, t_c / contactSteps): above, refused [s]
    double dtThermal = 0;           // thermal limit of the selected integrator [s]
    double contactSteps = 0;        // restitutionContactSteps(e) of the binding contact kind [-]
    double dtLimit = 0;             // min(dtMechanical, dtThermal): the largest step advised [s]
    std::string limiting;           // name of the binding limit
    std::string bound;              // its short name: contact | Rayleigh | thermal

    // Multi-line human-readable summary, one time scale a line.
    std::string text() const;
};

// Particles of a material and a range of radii that may be added after the set-up (e.g.
// injected during a run): the mechanical limits cover them as if they were there.
struct ExpectedParticles
{
    int material = 0;
    double rMin = 0, rMax = 0;  // [m], 0 < rMin <= rMax
    double speed = 0;           // the largest speed they may hit something at [m/s], >= 0
};

// The report for the owned particles of p as they are now (coupling fields included), with
// the per-particle conductance sums sumH of the set-up pass, and the particles expected
// (their Rayleigh and contact times; not their thermal limits, which need their contacts
// and coupling). Throws InputError if dt is not a finite positive value.
StabilityReport assessStability(const Particles& p, const MaterialTable& mats,
                                const PairTable& table, std::size_t nPlanes, std::size_t nMeshes,
                                const std::vector<double>& sumH, const DEMSettings& s,
                                TemperatureIntegrator integrator,
                                const std::vector<ExpectedParticles>& expected = {});

// Refuse (throw InputError naming the limit and the remedies) a dt above the report's limits,
// or only log the violation if s.allowUnstableTimeStep.
void enforceStability(const StabilityReport& r, const DEMSettings& s,
                      const std::function<void(const std::string&)>& log);

} // namespace thermalDEM
