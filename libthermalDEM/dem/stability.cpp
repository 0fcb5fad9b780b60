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

std::string StabilityReport::text() const
{
    std::ostringstream os;
    os.precision(4);
    os << "DEM stability report (dt = " << dt << " s)\n"
       << "  Rayleigh time step            " << rayleigh << " s\n"
       << "  Hertz contact time at " << impactSpeed << " m/s  " << contactDuration << " s\n"
       << "  mechanical limit on dt        " << dtMechanical << " s\n"
       << "  thermal, explicit m c/(H+hS)  " << thermalExplicit << " s\n"
       << "  thermal, conduction m c/H     " << thermalConduction << " s\n"
       << "  thermal limit on dt           " << dtThermal << " s\n"
       << "  drag relaxation m/beta        " << dragRelaxation << " s (exact update, no limit)\n"
       << "  binding limit: " << limiting << "\n";
    return os.str();
}

} // namespace thermalDEM

namespace thermalDEM {

namespace {
const double inf = std::numeric_limits<double>::infinity();

// Largest expected impact speed: the given one, or twice the fastest particle plus the free
// fall over the bed height plus the fastest fluid [m/s].
double expectedImpactSpeed(const Particles& p, const DEMSettings& s)
{
    double v = s.maxImpactSpeed;
    if (!(v <= 0)) return v;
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
    return v > 0 ? v : 1e-3;
}
}

StabilityReport assessStability(const Particles& p, const MaterialTable& mats,
                                const PairTable& table, std::size_t nPlanes, std::size_t nMeshes,
                                const std::vector<double>& sumH, const DEMSettings& s,
                                TemperatureIntegrator integrator)
{
    StabilityReport r;
    r.dt = s.dt;
    if (!(std::isfinite(s.dt) && s.dt > 0))
        throw InputError("DEM settings", "dt", str(s.dt), "a finite value > 0 [s]");
    const std::size_t n = p.nOwned;
    const double v = expectedImpactSpeed(p, s);
    r.impactSpeed = v;
    r.rayleigh = r.contactDuration = r.thermalExplicit = r.thermalConduction = inf;
    r.dragRelaxation = inf;
    for (std::size_t i = 0; i < n; ++i)
    {
        const int a = p.material[i];
        const Material& m = mats[a];
        const double R = p.radius[i], mass = p.mass[i];
        r.rayleigh = std::min(r.rayleigh, rayleighTimeStep(R, m.rho, m.E, m.nu));
        const double Es = table.pair(a, a).k.Estar;
        r.contactDuration = std::min(r.contactDuration,
                                     hertzContactDuration(0.5 * mass, Es, 0.5 * R, v));
        for (std::size_t w = 0; w < nPlanes; ++w)
        {
            const double Ew = table.plane(w, a).k.Estar;
            r.contactDuration = std::min(r.contactDuration, hertzContactDuration(mass, Ew, R, v));
        }
        for (std::size_t w = 0; w < nMeshes; ++w)
        {
            const double Ew = table.mesh(w, a).k.Estar;
            r.contactDuration = std::min(r.contactDuration, hertzContactDuration(mass, Ew, R, v));
        }
        const double mc = 1 / p.invHeatCapacity[i];
        if (s.conduction && sumH[i] > 0)
            r.thermalConduction = std::min(r.thermalConduction, mc / sumH[i]);
        if (sumH[i] + p.hS[i] > 0)
            r.thermalExplicit = std::min(r.thermalExplicit, mc / (sumH[i] + p.hS[i]));
        if (p.beta[i] > 0) r.dragRelaxation = std::min(r.dragRelaxation, mass / p.beta[i]);
    }
    const double dtR = s.rayleighFraction * r.rayleigh;
    const double dtC = r.contactDuration / s.contactSteps;
    r.dtMechanical = std::min(dtR, dtC);
    r.dtThermal = integrator == TemperatureIntegrator::explicitEuler ? r.thermalExplicit
                                                                     : r.thermalConduction;
    const double dtLim = std::min(r.dtMechanical, r.dtThermal);
    if (dtLim == dtR) r.limiting = "Rayleigh time step x rayleighFraction";
    else if (dtLim == dtC) r.limiting = "Hertz contact time / contactSteps";
    else r.limiting = "thermal limit of the " + s.temperatureIntegrator + " integrator";
    return r;
}

void enforceStability(const StabilityReport& r, const DEMSettings& s,
                      const std::function<void(const std::string&)>& log)
{
    const double dtR = s.rayleighFraction * r.rayleigh;
    const double dtC = r.contactDuration / s.contactSteps;
    const double v = r.impactSpeed;
    if (s.dt > r.dtMechanical)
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
        if (!s.allowUnstableTimeStep) throw InputError("DEM time step", "dt", str(s.dt), msg);
        log("Warning (allowUnstableTimeStep): dt = " + str(s.dt) + " s exceeds " + msg + "\n");
    }
    if (s.dt > r.dtThermal)
    {
        const std::string msg =
            "dt <= " + str(r.dtThermal) + " s, the stability limit m c_p/(sum H + h S) of the "
            + s.temperatureIntegrator + " temperature integrator; remedies: "
              "temperatureIntegrator exponential (convection exact), a smaller dt, or "
              "allowUnstableTimeStep";
        if (!s.allowUnstableTimeStep) throw InputError("DEM time step", "dt", str(s.dt), msg);
        log("Warning (allowUnstableTimeStep): dt = " + str(s.dt) + " s exceeds " + msg + "\n");
    }
}

} // namespace thermalDEM
