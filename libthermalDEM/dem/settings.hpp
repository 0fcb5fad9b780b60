// Settings of a DEM run (time step, gravity, switches, stability limits, hooks), as given by the
// caller to System. Plain data; System checks them in initialise().
#pragma once

#include "thermalDEM/common/vec3.hpp"

#include <functional>
#include <string>

namespace thermalDEM {

// The Verlet skin when none is given [m]: 0.4 r_max. A list build costs about as much as
// several steps of contacts, and a particle may move skin/2 before the next: on the flagship
// fluidized bed (2244 spheres of 1.5 mm, DEM step 5e-6 s) 0.4 r_max took 13 % less DEM time
// than 0.1 r_max, and 0.8 r_max no less than 0.4 r_max (docs/notes/2026-12-15-dem-phase.md).
inline double defaultSkin(double rMax) { return 0.4 * rMax; }

struct DEMSettings
{
    double dt = 0;                          // DEM time step [s]; 0: the advisor's limit
                                            // (StabilityReport::dtLimit, set by initialise())
    Vec3 gravity{0, 0, -9.81};              // [m/s2]
    double skin = 0;                        // Verlet skin [m]; 0: defaultSkin(largest radius)
    bool rollingFriction = true;            // EPSD rolling torque where muRoll > 0
    bool conduction = true;                 // contact conduction
    std::string conductionCorrection = "none";      // none | ZhouYuZulli | Morris
    std::string temperatureIntegrator = "explicit"; // explicit | exponential
    bool frictionalHeating = false;         // Phi_mu of seed eq. 13
    bool impactHeating = false;             // Phi_impact of seed eq. 13 (damping work)
    // Stability
    double maxImpactSpeed = 0;              // [m/s]; 0: estimated from gravity, size, uFluid
    double keptImpactSpeed = 0;             // [m/s]; > 0 (with maxImpactSpeed 0): an earlier
                                            // run's estimate, used instead of the particles'
                                            // (a restart), still raised by expected particles
    double rayleighFraction = 0.3;          // dt <= this * Rayleigh time
    double contactSteps = 20;               // dt <= Hertz contact time / this, else refused
    bool allowUnstableTimeStep = false;     // opt-out: only log the violation
    double energyGainTolerance = 0.02;      // contact released faster than e * approach * (1+tol)
    // Input checks
    double maxInitialOverlap = 0.05;        // largest overlap / smaller radius at start [-]
    // Log sink for the stability report etc.; empty: std::clog.
    std::function<void(const std::string&)> log;
    // Domain decomposition: called by step() after the drift, before the neighbour check and
    // the force pass, e.g. to refresh the ghosts' x, v, omega, T from their owners. Its
    // argument: whether this rank's owned particles moved far enough for a list rebuild; it
    // returns whether a neighbour rank said so of its own at this step, and the lists are then
    // rebuilt here too (on 2 ranks both rebuild at the same steps, and neither waits through
    // the other's rebuild; a rebuild changes no force, so the results are the same).
    // Empty: none.
    std::function<bool(bool)> afterDrift;
};

} // namespace thermalDEM
