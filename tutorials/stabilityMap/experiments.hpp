// The stability map's experiments: each runs one small scene with libthermalDEM's public API
// at a given step and says whether the method failed there, and by how much it erred.
// Owned by the map program (tutorials/stabilityMap); the GoogleTest (tests/stability) includes
// it from here.
//
//   contact      binary (or particle-wall) elastic impact, e = 1, mu = 0, no gravity; DEM step
//                against the advisor's dtMechanical = min(0.3 t_Rayleigh, t_c/20); with e < 1
//                the realised restitution against t_c / restitutionContactSteps(e)
//   thermal      one particle, convective conductance hS to a fixed fluid temperature; step
//                against the advisor's thermalExplicit = m c/(sum H + hS); "explicit" and
//                "exponential" temperature integrators
//   drag         one small sphere falling from rest in still air, beta from the Brown-Lawler
//                law at the current slip every step; step against the advisor's
//                dragRelaxation = m/beta (beta at the terminal slip); "explicit" = the caller
//                puts beta (u_f - v) into fExt every step, "exact" = the library's beta/uFluid
//                hook (exponential update)
#pragma once

#include "thermalDEM/dem/collectiveResponse.hpp"
#include "thermalDEM/dem/hertz.hpp"
#include "thermalDEM/dem/system.hpp"
#include "thermalDEM/exchange/drag.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace thermalDEM::stability {

// One run at one step.
struct Sample
{
    double dt = 0;          // [s]
    double ratio = 0;       // dt / predicted limit [-]
    bool stable = true;     // the run's verdict (see each experiment)
    bool oscillates = false;// relaxations only: the state crossed its equilibrium
    double error = 0;       // the experiment's error measure [-]
    double change = 0;      // contact only: KE after / KE before - 1, signed [-]
    bool detected = false;  // contact only: the library's energy-gain detection fired
    std::string note;       // why it was classed unstable
};

inline DEMSettings quiet(double dt)
{
    DEMSettings s;
    s.dt = dt;
    s.gravity = {0, 0, 0};
    s.allowUnstableTimeStep = true;     // the map runs past the advisor on purpose
    s.conduction = false;
    s.log = [](const std::string&) {};
    return s;
}

// ---------------------------------------------------------------------------------- contact

struct ContactCase
{
    std::string name = "pair";
    bool wall = false;          // particle on a plane instead of two particles
    double E = 1e7, nu = 0.3, rho = 2500, R = 1e-3;
    double speed = 1.0;         // relative approach speed [m/s]
    double e = 1;               // restitution of the material (damped contact when < 1)
    // classification: |KE after / KE before - 1| above this is a failure (1e-3, as for the realised restitution)
    double energyTolerance = 1e-3;
};

inline Material elasticMaterial(const ContactCase& c)
{
    Material m;
    m.name = "elastic";
    m.E = c.E;
    m.nu = c.nu;
    m.rho = c.rho;
    m.e = c.e;
    m.mu = 0;
    m.lambda = 1;
    m.cp = 1000;
    return m;
}

// Mass of one sphere of the case.
inline double elasticMass(const ContactCase& c)
{
    return c.rho * 4.0 / 3.0 * M_PI * c.R * c.R * c.R;
}

// The scene, the first touch `phase` (0..1) of a step after the start plus two steps.
inline System contactScene(const ContactCase& c, double dt, double phase)
{
    MaterialTable mats;
    mats.add(elasticMaterial(c));
    DEMSettings s = quiet(dt);
    s.maxImpactSpeed = c.speed;         // the advisor's t_c at the speed of this impact
    System sys(mats, s);
    const double gap = (2 + phase) * c.speed * dt;   // closes at the relative speed
    if (c.wall)
    {
        ParticleInit p;
        p.radius = c.R;
        p.x = {0, 0, c.R + gap};
        p.v = {0, 0, -c.speed};
        sys.addParticle(p);
        PlaneWall w;
        w.name = "floor";
        sys.addWall(w);
    }
    else
    {
        ParticleInit a, b;
        a.radius = b.radius = c.R;
        a.x = {-c.R - 0.5 * gap, 0, 0};
        b.x = {c.R + 0.5 * gap, 0, 0};
        a.v = {0.5 * c.speed, 0, 0};
        b.v = {-0.5 * c.speed, 0, 0};
        sys.addParticle(a);
        sys.addParticle(b);
    }
    return sys;
}

// The advisor's report for this impact (dt does not enter the limits).
inline StabilityReport contactReport(const ContactCase& c)
{
    System sys = contactScene(c, 1e-12, 0);
    sys.initialise();
    return sys.stability();
}

// One impact at step dt, first touch at `phase` of a step. Failure: kinetic energy after the
// impact off by more than c.energyTolerance, the library's energy-gain detection, no contact
// seen at any step (missed), or the bodies passed through each other (tunnelled).
inline Sample contactRun(const ContactCase& c, double dt, double phase)
{
    Sample r;
    r.dt = dt;
    System sys = contactScene(c, dt, phase);
    sys.initialise();
    const auto& p = sys.view();
    const double ke0 = sys.energy().kinetic;
    auto overlap = [&]()
    {
        if (c.wall) return c.R - p.x[0].z;
        return 2 * c.R - (p.x[1].x - p.x[0].x);     // signed: > 2R if they passed through
    };
    auto separating = [&]()
    {
        return c.wall ? p.v[0].z > 0 : p.v[1].x - p.v[0].x > 0;
    };
    bool touched = false;
    // generous budget: a resolved contact takes t_c/dt steps, plus the approach
    const double tc = hertzContactDuration(c.wall ? elasticMass(c) : 0.5 * elasticMass(c),
                                           effectiveModulus(c.E, c.nu, c.E, c.nu),
                                           c.wall ? c.R : 0.5 * c.R, c.speed);
    const long maxSteps = 10 + long(4 * tc / dt);
    bool passed = false;
    for (long k = 0; k < maxSteps; ++k)
    {
        sys.step();
        const double d = overlap();
        if (!c.wall && d > 2 * c.R) { passed = true; break; }    // centres crossed
        if (c.wall && p.x[0].z < 0) { passed = true; break; }    // centre through the plane
        if (d > 0) touched = true;
        else if (touched && separating()) break;
    }
    const double ke1 = sys.energy().kinetic;
    r.change = ke1 / ke0 - 1;
    r.error = std::abs(r.change);
    if (!std::isfinite(r.error)) r.error = std::numeric_limits<double>::infinity();
    if (passed) { r.stable = false; r.note = "tunnelled"; }
    else if (!touched) { r.stable = false; r.note = "missed"; }
    else if (!(overlap() < 0 && separating())) { r.stable = false; r.note = "not released"; }
    r.detected = sys.diagnostics().energyGainContacts > 0;
    if (r.stable && r.detected) { r.stable = false; r.note = "energy gain detected"; }
    if (r.error > c.energyTolerance)
    {
        if (r.stable) r.note = "energy error";
        r.stable = false;
    }
    if (passed) r.error = 1;        // the contact did nothing: a full error
    return r;
}

// The worst of `phases` first-touch phases at one step: a step is stable only if every phase is.
inline Sample contactWorst(const ContactCase& c, double dt, int phases = 8)
{
    Sample worst;
    worst.dt = dt;
    for (int k = 0; k < phases; ++k)
    {
        const Sample s = contactRun(c, dt, (k + 0.5) / phases);
        if (!(s.error <= worst.error)) { worst.error = s.error; worst.change = s.change; }
        if (!s.stable && worst.stable) { worst.stable = false; worst.note = s.note; }
        worst.detected |= s.detected;
    }
    return worst;
}

// The Hertz contact time of the case's impact [s] (the advisor's t_c for it).
inline double contactTime(const ContactCase& c)
{
    return contactReport(c).contactDuration;
}

// Realised restitution of one impact at step dt: e_r = sqrt(KE after / KE before) (head-on,
// frictionless, no rotation: the kinetic energy is that of the normal relative motion);
// error = |e_r - c.e|, the worst of `phases` first-touch phases. stable: every phase within
// c.energyTolerance of the input e and no other failure of contactRun.
inline Sample restitutionWorst(const ContactCase& c, double dt, int phases = 8)
{
    Sample worst;
    worst.dt = dt;
    for (int k = 0; k < phases; ++k)
    {
        Sample s = contactRun(c, dt, (k + 0.5) / phases);
        const double er = std::sqrt(std::max(0.0, 1 + s.change));
        const double err = std::abs(er - c.e);
        if (!(err <= worst.error)) { worst.error = err; worst.change = er - c.e; }
        // contactRun's own energy criterion is for e = 1; any other failure counts
        const bool ok = err <= c.energyTolerance && (s.stable || s.note == "energy error");
        if (!ok && worst.stable)
        {
            worst.stable = false;
            worst.note = err > c.energyTolerance ? "restitution error" : s.note;
        }
    }
    return worst;
}

// ---------------------------------------------------------------------------------- thermal

struct ThermalCase
{
    double R = 1e-3, rho = 2500, cp = 840;     // a 2 mm glass bead
    double tau = 1e-3;                         // m c/(hS) set through hS [s]
    double T0 = 300, TFluid = 400;             // [K]
};

// The scenes' one material: glass of density rho [kg/m3] and heat capacity cp [J/(kg K)].
inline Material glass(double rho, double cp)
{
    Material m;
    m.name = "glass";
    m.E = 6.3e10;
    m.nu = 0.25;
    m.rho = rho;
    m.lambda = 1;
    m.cp = cp;
    return m;
}

inline System thermalScene(const ThermalCase& c, double dt, const std::string& integrator)
{
    MaterialTable mats;
    mats.add(glass(c.rho, c.cp));
    DEMSettings s = quiet(dt);
    s.temperatureIntegrator = integrator;
    System sys(mats, s);
    ParticleInit p;
    p.radius = c.R;
    p.T = c.T0;
    sys.addParticle(p);
    const System::CouplingFields hooks = sys.coupling();
    hooks.hS[0] = sys.view().mass[0] * c.cp / c.tau;
    hooks.TFluid[0] = c.TFluid;
    return sys;
}

// The advisor's thermalExplicit for the scene (does not depend on dt).
inline double thermalLimit(const ThermalCase& c)
{
    System sys = thermalScene(c, 1e-12, "explicit");
    sys.initialise();
    return sys.stability().thermalExplicit;
}

// Run at dt = ratio * limit for max(40 steps, 10 relaxation times). stable: |T - T_f| after
// the run below its start value (the update decays); oscillates: T crossed T_f (beyond
// round-off); error: max over steps of |T - T_exact| / |T0 - T_f|.
inline Sample thermalRun(const ThermalCase& c, double ratio, const std::string& integrator)
{
    const double limit = thermalLimit(c);
    Sample r;
    r.ratio = ratio;
    r.dt = ratio * limit;
    System sys = thermalScene(c, r.dt, integrator);
    sys.initialise();
    const auto& p = sys.view();
    const double tau = p.mass[0] * c.cp / p.hS[0];
    const double d0 = c.T0 - c.TFluid;
    const long n = std::max(40L, long(std::ceil(10 * tau / r.dt)));
    for (long k = 1; k <= n; ++k)
    {
        sys.step();
        const double d = p.T[0] - c.TFluid;
        if (!std::isfinite(d)) { r.error = std::numeric_limits<double>::infinity(); break; }
        const double exact = d0 * std::exp(-k * r.dt / tau);
        r.error = std::max(r.error, std::abs(d - exact) / std::abs(d0));
        if (d * d0 < -1e-12 * d0 * d0) r.oscillates = true;
    }
    const double dn = p.T[0] - c.TFluid;
    r.stable = std::isfinite(dn) && std::abs(dn) < std::abs(d0);
    if (!r.stable) r.note = "grows";
    else if (r.oscillates) r.note = "overshoots T_f";
    return r;
}

// ------------------------------------------------------------------------------------- drag

struct DragCase
{
    double d = 100e-6, rho = 2500;          // glass sphere [m], [kg/m3]
    double rhoF = 1.2, nuF = 1.5e-5;        // air at 20 C [kg/m3], [m2/s]
    double g = 9.81;                        // [m/s2]; buoyancy (rho_f/rho = 5e-4) left out
};

inline double dragBeta(const DragCase& c, double slip)
{
    return exchange::BrownLawler({c.d, 1.0, slip, c.rhoF, c.nuF});
}

inline double dragMass(const DragCase& c)
{
    return c.rho * M_PI / 6 * c.d * c.d * c.d;
}

// Terminal speed: m g = beta(v) v, by fixed-point iteration (beta grows slowly with v).
inline double terminalSpeed(const DragCase& c)
{
    const double m = dragMass(c);
    double v = m * c.g / dragBeta(c, 0);
    for (int k = 0; k < 200; ++k) v = m * c.g / dragBeta(c, v);
    return v;
}

// The falling sphere at dt, starting with vertical velocity vz [m/s] (negative: down).
inline System dragScene(const DragCase& c, double dt, double vz = 0.0)
{
    MaterialTable mats;
    mats.add(glass(c.rho, 840));
    DEMSettings s = quiet(dt);
    s.gravity = {0, 0, -c.g};
    System sys(mats, s);
    ParticleInit p;
    p.radius = 0.5 * c.d;
    p.v = {0, 0, vz};
    sys.addParticle(p);
    return sys;
}

// The advisor's dragRelaxation m/beta with beta at the terminal slip (its smallest value in
// the run: beta grows with the slip).
inline double dragLimit(const DragCase& c)
{
    const double vt = terminalSpeed(c);
    System sys = dragScene(c, 1e-12, -vt);
    sys.coupling().beta[0] = dragBeta(c, vt);
    sys.initialise();
    return sys.stability().dragRelaxation;
}

// Reference: dv/dt = -g + beta(|v|)/m (0 - v), RK4 with steps of at most tau/400.
inline double dragReference(const DragCase& c, double v, double t)
{
    const double m = dragMass(c);
    auto a = [&](double u) { return -c.g - dragBeta(c, std::abs(u)) / m * u; };
    const double tau = m / dragBeta(c, terminalSpeed(c)), h0 = tau / 400;
    // past 50 relaxation times from any start the speed is terminal to round-off (e^-50)
    if (t > 50 * tau) return dragReference(c, v, 50 * tau);
    const long n = std::max(1L, long(std::ceil(t / h0)));
    const double h = t / n;
    for (long k = 0; k < n; ++k)
    {
        const double k1 = a(v), k2 = a(v + 0.5 * h * k1), k3 = a(v + 0.5 * h * k2),
                     k4 = a(v + h * k3);
        v += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return v;
}

// d ln beta / d ln slip of a drag law beta(slip) at a slip (central difference) [-].
inline double slipExponent(const std::function<double(double)>& beta, double slip)
{
    const double h = 1e-4;
    return (std::log(beta(slip * (1 + h))) - std::log(beta(slip * (1 - h))))
         / (std::log1p(h) - std::log1p(-h));
}

// d ln beta / d ln slip at the terminal slip: the drag force beta(|v|) v is stiffer than beta
// alone by the factor 1 + this.
inline double dragSlipExponent(const DragCase& c)
{
    return slipExponent([&](double u) { return dragBeta(c, u); }, terminalSpeed(c));
}

// One fall at dt, speed v0 (negative: down) at the start, n steps; beta from the law at the
// current slip before every step. explicit: fExt = beta (0 - v); otherwise the beta/uFluid hook.
// Calls seen(k, v) after step k; stops early if the speed leaves 1e3 v_t or is not finite
// (returns false then).
inline bool dragFall(const DragCase& c, double dt, bool explicitDrag, double v0, long n,
                     const std::function<void(long, double)>& seen)
{
    const double vt = terminalSpeed(c);
    System sys = dragScene(c, dt, v0);
    const auto& p = sys.view();
    const System::CouplingFields hooks = sys.coupling();
    auto setDrag = [&]()
    {
        const double beta = dragBeta(c, std::abs(p.v[0].z));
        if (explicitDrag) hooks.fExt[0] = {0, 0, -beta * p.v[0].z};
        else { hooks.beta[0] = beta; hooks.uFluid[0] = {0, 0, 0}; }
    };
    setDrag();              // before initialise: the first half kick uses these forces
    sys.initialise();
    for (long k = 1; k <= n; ++k)
    {
        setDrag();
        sys.step();
        const double v = p.v[0].z;
        if (!std::isfinite(v) || std::abs(v) > 1e3 * vt) return false;
        seen(k, v);
    }
    return true;
}

// At dt = ratio * limit, method "explicit" (the caller puts beta (u_f - v) into fExt every
// step) or "exact" (the library's beta/uFluid hook):
//   stable     a perturbation of 1e-4 v_t about the terminal speed has decayed after 400 steps
//              (the larger |v - v_t| of the last two steps below the initial one: a period-2
//              oscillation counts at its peak), and the fall from rest did not blow up;
//   oscillates the fall from rest passed v_t;
//   error      max over the fall from rest (max(60 steps, 15 m/beta)) of |v - v_ref| / v_t.
inline Sample dragRun(const DragCase& c, double ratio, const std::string& method,
                      bool withError = true)
{
    const double limit = dragLimit(c), vt = terminalSpeed(c);
    const bool explicitDrag = method == "explicit";
    Sample r;
    r.ratio = ratio;
    r.dt = ratio * limit;
    // fall from rest
    double vRef = 0;
    const long n = std::max(60L, long(std::ceil(15 * limit / r.dt)));
    const bool finite = dragFall(c, r.dt, explicitDrag, 0.0, n, [&](long k, double v)
    {
        if (withError)
        {
            // past 50 relaxation times the reference is terminal to round-off (e^-50)
            vRef = (k - 1) * r.dt > 50 * limit ? -vt : dragReference(c, vRef, r.dt);
            r.error = std::max(r.error, std::abs(v - vRef) / vt);
        }
        if (-v > vt * (1 + 1e-9)) r.oscillates = true;
    });
    // small perturbation about the terminal speed
    const double d0 = 1e-4 * vt;
    const long m = 400;
    double last = 0;
    const bool finite2 = dragFall(c, r.dt, explicitDrag, -vt - d0, m, [&](long k, double v)
    {
        if (k >= m - 1) last = std::max(last, std::abs(v + vt));
    });
    const bool decays = finite2 && last < d0;
    r.stable = finite && decays;
    if (!finite) r.error = std::numeric_limits<double>::infinity();
    if (!decays) r.note = "perturbation grows";
    if (!finite) r.note += std::string(r.note.empty() ? "" : "; ") + "fall from rest diverged";
    if (r.stable && r.oscillates) r.note = "overshoots v_t";
    return r;
}

// ---------------------------------------------------------------------------------- search

// Smallest ratio on a log grid [lo, hi] (pointsPerOctave) at which fails(ratio) holds, refined by
// bisection (in log ratio, to relative tol) between it and the grid point before; the first
// grid point must not fail. Returns +inf if nothing in [lo, hi] fails.
inline double failureRatio(const std::function<bool(double)>& fails, double lo, double hi,
                           int pointsPerOctave = 8, double tol = 1e-3)
{
    const double q = std::pow(2.0, 1.0 / pointsPerOctave);
    double a = lo;
    if (fails(a)) return lo;            // caller's bracket was wrong: report the lower end
    for (double b = lo * q; b <= hi * (1 + 1e-12); b *= q)
    {
        if (fails(b))
        {
            while (b / a > 1 + tol)
            {
                const double m = std::sqrt(a * b);
                (fails(m) ? b : a) = m;
            }
            return std::sqrt(a * b);
        }
        a = b;
    }
    return std::numeric_limits<double>::infinity();
}

// --------------------------------------------------------------------------------- coupling

// A dense layer of glass spheres in water, one fluid cell in a column: the fluid fraction
// alpha of the layer is held, the mixture flux j through the column is the inlet's, and the
// fluid's inertia is neglected against the drag (docs/notes/2026-12-15-coupling-runaway.md).
// At every coupling step the experiment plays the fluid solve: from a reference velocity of
// the particles (their mean v_ref) it sets
//     u_f = (j - (1 - alpha) v_ref)/alpha                          (continuity)
//     F_p = r <beta> (u_f - v_ref) + rho_f V_p g,  r = (1-alpha)/alpha   (pressure gradient)
// and holds u_f (the beta/uFluid hook) and F_p (fExt) over the DEM steps of that coupling
// step; beta (Brown-Lawler, exchange/drag.hpp) at each particle's slip at the step's start.
// Schemes:
//   end       v_ref = the particles' velocity at the end of the last coupling step: the
//             frozen response whose limit the solver prints (frozenResponseLimit)
//   mean      v_ref = their displacement over the last coupling step / dt: what the solver's
//             fluid sees with `collectiveResponse no` (drag impulses, d(alpha)/dt from positions)
//   response  as end, plus the library's CollectiveResponse at every DEM step (the solver's
//             default); its bound is on the DEM step
// Scenes: `screen`: columns of touching spheres (spaced 1.02 d sideways) pushed by 1.5 x their
// buoyant weight against a plane screen above them; otherwise the layer floats (drag = buoyant
// weight, spheres spaced 1.02 d, no contacts) with no wall within reach. In both, alpha is
// held at 1 - pi/6 (simple cubic packing), a parameter of the model, not the layer's packing.
struct CouplingCase
{
    std::string scheme = "end";
    bool screen = true;
    int nx = 6, layers = 4;             // nx x nx spheres per layer
    double d = 1e-3, rho = 2500;        // glass [m], [kg/m3]
    double rhoF = 1000, nuF = 1e-6;     // water [kg/m3], [m2/s]
    double g = 9.81;                    // [m/s2]
    double push = 1.5;                  // screen: drag / buoyant weight at rest
    double perturbation = 0.1;          // initial collective velocity, down, / the
                                        // interstitial speed j/alpha [-]
    int steps = 80;                     // coupling steps per run
    int subSteps = 0;                   // DEM steps per coupling step (0: from the contact
                                        // limit with the screen, else 20)
};

inline double couplingAlpha(const CouplingCase&) { return 1 - M_PI / 6; }

inline double couplingBeta(const CouplingCase& c, double slip)
{
    return exchange::BrownLawler({c.d, couplingAlpha(c), slip, c.rhoF, c.nuF});
}

inline double couplingMass(const CouplingCase& c) { return c.rho * M_PI / 6 * c.d * c.d * c.d; }

// The mixture flux j [m/s] at which the layer at rest takes push x its buoyant weight from
// the fluid: beta(j/alpha) j/alpha^2 = push (rho - rho_f) V_p g (the cell's total drag plus
// pressure part per particle, beta (j - v)/alpha^2 at v = 0).
inline double couplingFlux(const CouplingCase& c)
{
    const double a = couplingAlpha(c), V = M_PI / 6 * c.d * c.d * c.d;
    const double W = (c.screen ? c.push : 1.0) * (c.rho - c.rhoF) * V * c.g;
    double lo = 0, hi = 1;
    for (int k = 0; k < 200; ++k)
    {
        const double j = 0.5 * (lo + hi);
        (couplingBeta(c, j / a) * j / (a * a) > W ? hi : lo) = j;
    }
    return 0.5 * (lo + hi);
}

// m/beta at rest in the layer [s].
inline double couplingTau(const CouplingCase& c)
{
    return couplingMass(c) / couplingBeta(c, couplingFlux(c) / couplingAlpha(c));
}

// The predicted limit: frozenResponseLimit(m/beta, alpha), the step printed and enforced by
// the solver (on the CFD step for end and mean, on the DEM step for response) [s].
inline double couplingLimit(const CouplingCase& c)
{
    return frozenResponseLimit(couplingTau(c), couplingAlpha(c));
}

struct CouplingRun
{
    bool finite = true;
    std::vector<double> mean;       // the layer's mean vertical velocity after each step [m/s]
    double maxSpeed = 0;            // fastest particle over the run [m/s]
};

// One run: coupling step dt of n DEM steps (subSteps, default 20, or with the screen's
// contacts enough to stay at half the contact limit); for `response` dt is the DEM step and a
// coupling step has subSteps of them (default 20). Particle indices do not change in a run (no
// sortSpatially, no transfer).
inline CouplingRun couplingRun(const CouplingCase& c, double dt)
{
    const double a = couplingAlpha(c), r = (1 - a) / a, R = 0.5 * c.d;
    const double j = couplingFlux(c), V = M_PI / 6 * c.d * c.d * c.d;
    Material m = glass(c.rho, 840);
    m.E = 1e7;                          // softened as the flagship's beads
    m.e = 0.9;
    m.mu = 0.3;
    MaterialTable mats;
    mats.add(m);
    const bool response = c.scheme == "response";
    // DEM step: a whole fraction of dt below the contact limit at the impact speed
    DEMSettings s = quiet(dt);
    s.gravity = {0, 0, -c.g};
    s.maxImpactSpeed = 0.05;            // the layer's contacts see mm/s
    double dtDEM = dt;
    long n = c.subSteps > 0 ? c.subSteps : 20;
    if (!response && c.screen)      // contacts: DEM steps of half the contact limit or less
    {
        System probe(mats, s);
        ParticleInit p;
        p.radius = R;
        probe.addParticle(p);
        probe.initialise();
        const double lim = probe.stability().dtMechanical;
        n = c.subSteps > 0 ? c.subSteps : long(std::ceil(dt / (0.5 * lim)));
    }
    if (!response) dtDEM = dt / n;
    s.dt = dtDEM;
    System sys(mats, s);
    const double gap = 1.02 * c.d;     // lateral spacing: no side contacts, 0.02 d to the walls
    const double L = c.nx * gap + 0.02 * c.d, H = (c.layers + 40) * c.d;
    const double top = c.screen ? H - R : 0.5 * H + 0.5 * c.layers * c.d;
    for (int k = 0; k < c.layers; ++k)
        for (int iy = 0; iy < c.nx; ++iy)
            for (int ix = 0; ix < c.nx; ++ix)
            {
                ParticleInit p;
                p.radius = R;
                p.x = {(ix + 0.5) * gap + 0.01 * c.d, (iy + 0.5) * gap + 0.01 * c.d,
                       top - k * (c.screen ? c.d : gap)};
                p.v = {0, 0, -c.perturbation * j / a};
                sys.addParticle(p);
            }
    auto plane = [&](const char* name, Vec3 point, Vec3 normal)
    {
        PlaneWall w;
        w.name = name;
        w.point = point;
        w.normal = normal;
        sys.addWall(w);
    };
    plane("floor", {0, 0, 0}, {0, 0, 1});
    if (c.screen) plane("screen", {0, 0, H}, {0, 0, -1});
    plane("x0", {0, 0, 0}, {1, 0, 0});
    plane("x1", {L, 0, 0}, {-1, 0, 0});
    plane("y0", {0, 0, 0}, {0, 1, 0});
    plane("y1", {0, L, 0}, {0, -1, 0});
    const auto& p = sys.view();
    const std::size_t N = p.x.size();
    std::vector<double> z0(N);
    std::vector<double> vRef(N);
    for (std::size_t i = 0; i < N; ++i) vRef[i] = p.v[i].z;
    // the fluid solve
    auto solve = [&]()
    {
        double vm = 0;
        for (std::size_t i = 0; i < N; ++i) vm += vRef[i] / N;
        const double uf = (j - (1 - a) * vm) / a;
        const System::CouplingFields h = sys.coupling();
        double drag = 0;
        for (std::size_t i = 0; i < N; ++i)
        {
            h.beta[i] = couplingBeta(c, std::abs(uf - p.v[i].z));
            h.uFluid[i] = {0, 0, uf};
            drag += h.beta[i] * (uf - vRef[i]) / N;
        }
        for (std::size_t i = 0; i < N; ++i) h.fExt[i] = {0, 0, r * drag + c.rhoF * V * c.g};
        for (std::size_t i = 0; i < N; ++i) z0[i] = p.x[i].z;
    };
    // the response of one coupling step, from the state after its fluid solve
    auto respond = [&]()
    {
        if (response)
            sys.beginCollectiveResponse(std::vector<long>(N, 0), std::vector<double>(N, r));
    };
    CouplingRun out;
    solve();            // the first forces; the response needs the initialised state
    sys.initialise();
    respond();
    for (int k = 0; k < c.steps; ++k)
    {
        sys.run(n);
        double vm = 0;
        for (std::size_t i = 0; i < N; ++i)
        {
            const double vi = c.scheme == "mean" ? (p.x[i].z - z0[i]) / (n * dtDEM) : p.v[i].z;
            vRef[i] = vi;
            vm += p.v[i].z / N;
            out.maxSpeed = std::max(out.maxSpeed, norm(p.v[i]));
        }
        out.mean.push_back(vm);
        if (!std::isfinite(vm) || out.maxSpeed > 1e3 * j / a) { out.finite = false; break; }
        solve();
        respond();
    }
    return out;
}

// d ln beta / d ln slip at rest in the layer (central difference) [-]: beta frozen at the
// slip of the step's start makes the fluid force stiffer than the frozen-response law counts.
inline double couplingSlipExponent(const CouplingCase& c)
{
    return slipExponent([&](double u) { return couplingBeta(c, u); },
                        couplingFlux(c) / couplingAlpha(c));
}

// Where the linear model of the scheme, with beta's slip exponent s, first grows: the ratio
// dt / couplingLimit(c). Per coupling step, with e = exp(-dt/tau), q = (tau/dt)(1 - e),
// k = 1/alpha^2 - 1, r = (1 - alpha)/alpha, w the deviation at the end of the step and v_m its
// mean over the step, the frozen force is -beta F with
//     end:   F = (k + s/alpha^2) w                 (g = e - (1 - e) F/w, grows below -1)
//     mean:  F = (k + s r/alpha) v_m + (s/alpha) w
// and w' = e w - (1 - e) F, v_m' = q w - (1 - q) F (the spectral radius reaches 1).
// s = 0 gives frozenResponseLimit for end. response: 1 (its bound is the same law on the DEM
// step; beta frozen over the coupling step adds a part that cannot grow for s < 1).
inline double couplingModelRatio(const CouplingCase& c)
{
    if (c.scheme == "response") return 1.0;
    const double a = couplingAlpha(c), k = 1 / (a * a) - 1, r = (1 - a) / a;
    const double sx = couplingSlipExponent(c), tau = couplingTau(c), lim = couplingLimit(c);
    auto radius = [&](double dt)
    {
        const double e = std::exp(-dt / tau), q = tau / dt * (1 - e);
        double m11, m12, m21, m22;
        if (c.scheme == "end")
        {
            const double K = k + sx / (a * a);
            m11 = e - (1 - e) * K; m12 = 0; m21 = q - (1 - q) * K; m22 = 0;
        }
        else
        {
            const double Kv = k + sx * r / a, Kw = sx / a;
            m11 = e - (1 - e) * Kw; m12 = -(1 - e) * Kv;
            m21 = q - (1 - q) * Kw; m22 = -(1 - q) * Kv;
        }
        const double tr = m11 + m22, det = m11 * m22 - m12 * m21, disc = tr * tr - 4 * det;
        if (disc < 0) return std::sqrt(det);
        return 0.5 * (std::abs(tr) + std::sqrt(disc));
    };
    return failureRatio([&](double q) { return radius(q * lim) > 1; }, 1.0 / 64, 64, 16, 1e-6);
}

// At dt = ratio x couplingLimit(c), c.steps coupling steps from the initial kick:
//   error (the blow-up measure)  the growth of the collective motion over the second half of
//                                the run: the largest |mean velocity| in the last quarter of
//                                the steps / the largest in the second quarter (after the
//                                kick's transient); 1 = neither growing nor decaying
//   stable                       the run stayed finite, and error <= 1 or the last quarter's
//                                motion below the kick (a pressed layer keeps a bounded
//                                rattle against the screen at some steps: not a blow-up)
//   oscillates                   the mean velocity changed sign (both sides above 1e-6 of the
//                                kick: round-off about rest does not count)
inline Sample couplingSample(const CouplingCase& c, double ratio)
{
    Sample s;
    s.ratio = ratio;
    s.dt = ratio * couplingLimit(c);
    const CouplingRun run = couplingRun(c, s.dt);
    const double v0 = c.perturbation * couplingFlux(c) / couplingAlpha(c);
    const std::size_t n = run.mean.size(), N = std::size_t(c.steps);
    double second = 0, last = 0;
    for (std::size_t k = N / 4; k < std::min(n, N / 2); ++k) second = std::max(second, std::abs(run.mean[k]));
    for (std::size_t k = 3 * N / 4; k < n; ++k) last = std::max(last, std::abs(run.mean[k]));
    for (std::size_t k = 1; k < n; ++k)
        if (run.mean[k] * run.mean[k - 1] < 0 && std::abs(run.mean[k]) > 1e-6 * v0
            && std::abs(run.mean[k - 1]) > 1e-6 * v0)
            s.oscillates = true;
    const bool finite = run.finite && n == N;
    s.error = finite ? (second > 0 ? last / second : 0) : std::numeric_limits<double>::infinity();
    s.stable = finite && (s.error <= 1 || last < v0);
    if (!finite) s.note = "diverged";
    else if (!s.stable) s.note = "collective motion grows";
    return s;
}

} // namespace thermalDEM::stability
