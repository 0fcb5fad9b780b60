#include "thermalDEM/dem/stability.hpp"

#include "thermalDEM/common/error.hpp"
#include "thermalDEM/dem/hertz.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace thermalDEM {

double rayleighTimeStep(double R, double rho, double E, double nu)
{
    const double pi = 3.14159265358979323846;
    const double G = E / (2 * (1 + nu));
    return pi * R * std::sqrt(rho / G) / (0.1631 * nu + 0.8766);
}

double restitutionContactSteps(double e)
{
    if (!(e > 0 && e <= 1))
        throw InputError("restitution contact steps", "e", str(e), "0 < e <= 1");
    // (e, steps): the measured first failure of |e_real - e| <= 1e-3 (worst of pair and wall,
    // 8 touch phases, scanned from small steps up on a 2^(1/8) grid and bisected), x 1.1.
    // Measured: e 1: 13.1, 0.97: 16.5, 0.95: 23.1, 0.9: 33.7, 0.8: 49.2, 0.7: 85.8, 0.6: 119.3,
    // 0.5: 161.5, 0.4: 204.0, 0.3: 244.4, 0.2: 272.9, 0.1: 264.7, 0.05: 220.8, 0.02: 153.9.
    static const double node[][2] = {{0.2, 301}, {0.3, 269}, {0.4, 225}, {0.5, 178},
                                     {0.6, 132}, {0.7, 95},  {0.8, 55},  {0.9, 38},
                                     {0.95, 26}, {0.97, 20}, {1.0, 20}};
    const int n = sizeof(node) / sizeof(node[0]);
    if (e <= node[0][0]) return node[0][1];
    for (int k = 1; k < n; ++k)
    {
        if (e <= node[k][0])
        {
            const double w = (e - node[k - 1][0]) / (node[k][0] - node[k - 1][0]);
            return node[k - 1][1] + w * (node[k][1] - node[k - 1][1]);
        }
    }
    return node[n - 1][1];
}

std::string StabilityReport::text() const
{
    std::ostringstream os;
    os.precision(4);
    os << "DEM stability report (dt = " << dt << " s)\n"
       << "  Rayleigh time step            " << rayleigh << " s\n"
       << "  Hertz contact time at " << impactSpeed << " m/s  " << contactDuration << " s\n"
       << "  steps per contact time        " << contactSteps << " (restitution to 1e-3)\n"
       << "  mechanical limit on dt        " << dtMechanical << " s (refused above "
       << dtRefused << " s)\n"
       << "  thermal, explicit m c/(H+hS)  " << thermalExplicit << " s\n"
       << "  thermal, conduction m c/H     " << thermalConduction << " s\n"
       << "  thermal limit on dt           " << dtThermal << " s\n"
       << "  drag relaxation m/beta        " << dragRelaxation << " s (exact update, no limit)\n"
       << "  binding limit: " << limiting << " (largest step advised " << dtLimit << " s)\n";
    return os.str();
}

} // namespace thermalDEM

namespace thermalDEM {

namespace {
const double inf = std::numeric_limits<double>::infinity();

// Largest expected impact speed: the given one, or twice the fastest particle plus the free
// fall over the bed height plus the fastest fluid (or the estimate kept from an earlier run),
// and at least the speed of any particles expected to be added [m/s] (an empty start fed by
// injection has only those).
double expectedImpactSpeed(const Particles& p, const DEMSettings& s,
                           const std::vector<ExpectedParticles>& expected)
{
    double v = s.maxImpactSpeed;
    if (!(v <= 0)) return v;
    if (s.keptImpactSpeed > 0)
    {
        v = s.keptImpactSpeed;
        for (const ExpectedParticles& e : expected) v = std::max(v, e.speed);
        return v;
    }
    const std::size_t n = p.nOwned;
    const double g = norm(s.gravity);
    const Vec3 gh = g > 0 ? (1 / g) * s.gravity : Vec3{};
    double lo = inf, hi = -inf, vmax = 0, umax = 0, rmax = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        lo = std::min(lo, dot(p.x[i], gh));
        hi = std::max(hi, dot(p.x[i], gh));
        vmax = std::max(vmax, norm(p.v[i]));
        umax = std::max(umax, norm(p.uFluid[i]));
        rmax = std::max(rmax, p.radius[i]);
    }
    const double H = n ? hi - lo + 2 * rmax : 0;
    v = 2 * vmax + std::sqrt(2 * g * H) + umax;
    for (const ExpectedParticles& e : expected) v = std::max(v, e.speed);
    return v > 0 ? v : 1e-3;
}
}

StabilityReport assessStability(const Particles& p, const MaterialTable& mats,
                                const PairTable& table, std::size_t nPlanes, std::size_t nMeshes,
                                const std::vector<double>& sumH, const DEMSettings& s,
                                TemperatureIntegrator integrator,
                                const std::vector<ExpectedParticles>& expected)
{
    StabilityReport r;
    r.dt = s.dt;
    if (!(std::isfinite(s.dt) && s.dt >= 0))
        throw InputError("DEM settings", "dt", str(s.dt),
                         "a finite value > 0 [s], or 0 for the advisor's limit");
    const std::size_t n = p.nOwned;
    const double v = expectedImpactSpeed(p, s, expected);
    r.impactSpeed = v;
    r.rayleigh = r.contactDuration = r.thermalExplicit = r.thermalConduction = inf;
    r.dragRelaxation = inf;
    double dtC = inf;
    // each contact kind's t_c and its step count; the binding one is reported
    auto contact = [&](const PairKernel& k, double mstar, double Rstar)
    {
        const double tc = hertzContactDuration(mstar, k.k.Estar, Rstar, v);
        const double steps = restitutionContactSteps(k.e);
        r.contactDuration = std::min(r.contactDuration, tc);
        if (tc / steps < dtC)
        {
            dtC = tc / steps;
            r.contactSteps = steps;
        }
    };
    // The contact time of a pair, t_c ~ (m*^2/(R* E*^2 v))^(1/5), taken over the particles of
    // two materials: along either radius (mass following it) ln(m*^2/R*) rises and then at most
    // falls, so its smallest value over [r_min, r_max] x [r_min, r_max] is at a corner. Each
    // material's smallest and largest particle are enough; a wall pair's m^2/R rises with R, so
    // its smallest particle is. A bed of one size and material gives its one pair (m/2, R/2).
    struct Extremes { double rLo = inf, mLo = 0, rHi = 0, mHi = 0; };
    std::vector<Extremes> ext(mats.size());
    for (std::size_t i = 0; i < n; ++i)
    {
        Extremes& e = ext[p.material[i]];
        if (p.radius[i] < e.rLo) { e.rLo = p.radius[i]; e.mLo = p.mass[i]; }
        if (p.radius[i] > e.rHi) { e.rHi = p.radius[i]; e.mHi = p.mass[i]; }
    }
    const double pi = 3.14159265358979323846;
    for (const ExpectedParticles& x : expected)
    {
        const Material& m = mats[x.material];
        Extremes& e = ext[x.material];
        for (const double R : {x.rMin, x.rMax})
        {
            const double mass = m.rho * 4.0 / 3.0 * pi * R * R * R;    // as Particles::add
            if (R < e.rLo) { e.rLo = R; e.mLo = mass; }
            if (R > e.rHi) { e.rHi = R; e.mHi = mass; }
            r.rayleigh = std::min(r.rayleigh, rayleighTimeStep(R, m.rho, m.E, m.nu));
        }
    }
    auto pairOf = [&](const PairKernel& k, double m1, double r1, double m2, double r2)
    {
        if (m1 == m2 && r1 == r2) contact(k, 0.5 * m1, 0.5 * r1);
        else contact(k, effectiveMass(m1, m2), effectiveRadius(r1, r2));
    };
    for (std::size_t a = 0; a < ext.size(); ++a)
    {
        const Extremes& ea = ext[a];
        if (!(ea.rHi > 0)) continue;                    // no particle of this material
        for (std::size_t b = a; b < ext.size(); ++b)
        {
            const Extremes& eb = ext[b];
            if (!(eb.rHi > 0)) continue;
            const PairKernel& k = table.pair(int(a), int(b));
            pairOf(k, ea.mLo, ea.rLo, eb.mLo, eb.rLo);
            pairOf(k, ea.mLo, ea.rLo, eb.mHi, eb.rHi);
            pairOf(k, ea.mHi, ea.rHi, eb.mLo, eb.rLo);
            pairOf(k, ea.mHi, ea.rHi, eb.mHi, eb.rHi);
        }
        for (std::size_t w = 0; w < nPlanes; ++w) contact(table.plane(w, int(a)), ea.mLo, ea.rLo);
        for (std::size_t w = 0; w < nMeshes; ++w) contact(table.mesh(w, int(a)), ea.mLo, ea.rLo);
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        const int a = p.material[i];
        const Material& m = mats[a];
        const double R = p.radius[i], mass = p.mass[i];
        r.rayleigh = std::min(r.rayleigh, rayleighTimeStep(R, m.rho, m.E, m.nu));
        const double mc = 1 / p.invHeatCapacity[i];
        if (s.conduction && sumH[i] > 0)
            r.thermalConduction = std::min(r.thermalConduction, mc / sumH[i]);
        if (sumH[i] + p.hS[i] > 0)
            r.thermalExplicit = std::min(r.thermalExplicit, mc / (sumH[i] + p.hS[i]));
        if (p.beta[i] > 0) r.dragRelaxation = std::min(r.dragRelaxation, mass / p.beta[i]);
    }
    const double dtR = s.rayleighFraction * r.rayleigh;
    r.dtRefused = std::min(dtR, r.contactDuration / s.contactSteps);
    r.dtMechanical = std::min(std::min(dtR, dtC), r.dtRefused);   // never above the refusal
    r.dtThermal = integrator == TemperatureIntegrator::explicitEuler ? r.thermalExplicit
                                                                     : r.thermalConduction;
    r.dtLimit = std::min(r.dtMechanical, r.dtThermal);
    if (r.dtLimit == dtR)
    {
        r.limiting = "Rayleigh time step x rayleighFraction";
        r.bound = "Rayleigh";
    }
    else if (r.dtLimit == dtC)
    {
        r.limiting = "Hertz contact time / restitutionContactSteps(e)";
        r.bound = "contact";
    }
    else if (r.dtLimit == r.dtRefused)
    {
        r.limiting = "Hertz contact time / contactSteps";
        r.bound = "contact";
    }
    else
    {
        r.limiting = "thermal limit of the " + s.temperatureIntegrator + " integrator";
        r.bound = "thermal";
    }
    if (r.dt == 0) r.dt = r.dtLimit;
    return r;
}

void enforceStability(const StabilityReport& r, const DEMSettings& s,
                      const std::function<void(const std::string&)>& log)
{
    const double dtR = s.rayleighFraction * r.rayleigh;
    const double dtC = r.contactDuration / s.contactSteps;
    const double v = r.impactSpeed;
    const double dt = r.dt;
    if (dt > r.dtRefused)
    {
        const std::string msg =
            (dtR <= dtC ? "dt <= " + str(s.rayleighFraction) + " x Rayleigh time step "
                              + str(r.rayleigh) + " s = " + str(dtR) + " s"
                        : "dt <= Hertz contact time " + str(r.contactDuration) + " s at impact speed "
                              + str(v) + " m/s / contactSteps " + str(s.contactSteps) + " = "
                              + str(dtC) + " s")
            + "; remedies: a smaller dt, a softer Young's modulus (contact time grows as "
              "E^-2/5, use a conductionCorrection for heat), a smaller maxImpactSpeed if the "
              "estimate " + str(v) + " m/s is pessimistic, or allowUnstableTimeStep";
        if (!s.allowUnstableTimeStep) throw InputError("DEM time step", "dt", str(dt), msg);
        log("Warning (allowUnstableTimeStep): dt = " + str(dt) + " s exceeds " + msg + "\n");
    }
    else if (dt > r.dtMechanical)
    {
        log("Warning: dt = " + str(dt) + " s is above " + str(r.dtMechanical)
            + " s = Hertz contact time " + str(r.contactDuration) + " s / "
            + str(r.contactSteps) + " steps, the step up to which an impact realises its "
              "restitution to 1e-3 (restitutionContactSteps); the realised restitution may be "
              "off by more; a smaller dt (or the advisor's dtLimit) holds it\n");
    }
    if (dt > r.dtThermal)
    {
        const std::string msg =
            "dt <= " + str(r.dtThermal) + " s, the stability limit m c_p/(sum H + h S) of the "
            + s.temperatureIntegrator + " temperature integrator; remedies: "
              "temperatureIntegrator exponential (convection exact), a smaller dt, or "
              "allowUnstableTimeStep";
        if (!s.allowUnstableTimeStep) throw InputError("DEM time step", "dt", str(dt), msg);
        log("Warning (allowUnstableTimeStep): dt = " + str(dt) + " s exceeds " + msg + "\n");
    }
}

} // namespace thermalDEM
