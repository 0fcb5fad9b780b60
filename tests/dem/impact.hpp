// Test helper: run one binary impact (sphere-sphere or sphere-plane) and measure it.
#pragma once

#include "thermalDEM/dem/hertz.hpp"
#include "thermalDEM/dem/system.hpp"

#include <cmath>

namespace thermalDEM::test {

inline Material material(const char* name, double E, double nu, double rho, double e = 1,
                         double mu = 0)
{
    Material m;
    m.name = name;
    m.E = E;
    m.nu = nu;
    m.rho = rho;
    m.e = e;
    m.mu = mu;
    m.lambda = 1;
    m.cp = 1000;
    return m;
}

// Quiet settings for verification runs: no gravity, no log output.
inline DEMSettings quietSettings(double dt)
{
    DEMSettings s;
    s.dt = dt;
    s.gravity = {0, 0, 0};
    s.log = [](const std::string&) {};
    return s;
}

struct ImpactResult
{
    double deltaMax = 0, forceMax = 0, duration = 0;
    Vec3 v1, v2, w1, w2;          // after the impact
    long energyGainContacts = 0;
};

// Runs sys until the contact has ended (overlap negative again after having been positive).
// Overlap is measured between particle 0 and particle 1, or particle 0 and plane 0 if
// there is one particle only.
inline ImpactResult runImpact(System& sys, long maxSteps = 10000000)
{
    sys.initialise();
    const auto& p = sys.view();
    ImpactResult r;
    bool touched = false;
    auto overlap = [&]()
    {
        if (p.size() >= 2) return p.radius[0] + p.radius[1] - norm(p.x[0] - p.x[1]);
        return p.radius[0] - signedDistance(sys.planes()[0], p.x[0]);
    };
    for (long k = 0; k < maxSteps; ++k)
    {
        sys.step();
        const double d = overlap();
        if (d > 0)
        {
            touched = true;
            r.duration += sys.settings().dt;
            r.deltaMax = std::max(r.deltaMax, d);
            r.forceMax = std::max(r.forceMax, norm(p.f[0]));
        }
        else if (touched)
        {
            break;
        }
    }
    r.v1 = p.v[0];
    r.w1 = p.omega[0];
    if (p.size() >= 2)
    {
        r.v2 = p.v[1];
        r.w2 = p.omega[1];
    }
    r.energyGainContacts = sys.diagnostics().energyGainContacts;
    return r;
}

} // namespace thermalDEM::test
