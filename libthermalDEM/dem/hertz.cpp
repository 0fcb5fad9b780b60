#include "thermalDEM/dem/hertz.hpp"

#include "thermalDEM/common/error.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <utility>

namespace thermalDEM {

double effectiveModulus(double Ei, double nui, double Ej, double nuj)
{
    double s = (1 - nui * nui) / Ei;
    if (Ej > 0) s += (1 - nuj * nuj) / Ej;
    return 1 / s;
}

double effectiveShearModulus(double Ei, double nui, double Ej, double nuj)
{
    double s = 2 * (2 - nui) * (1 + nui) / Ei;
    if (Ej > 0) s += 2 * (2 - nuj) * (1 + nuj) / Ej;
    return 1 / s;
}

double effectiveRadius(double Ri, double Rj)
{
    return Rj > 0 ? Ri * Rj / (Ri + Rj) : Ri;
}

double effectiveMass(double mi, double mj)
{
    return mj > 0 ? mi * mj / (mi + mj) : mi;
}

double hertzMaxOverlap(double mstar, double Estar, double Rstar, double v)
{
    return std::pow(15 * mstar * v * v / (16 * Estar * std::sqrt(Rstar)), 0.4);
}

double hertzMaxForce(double mstar, double Estar, double Rstar, double v)
{
    return hertzForce(Estar, Rstar, hertzMaxOverlap(mstar, Estar, Rstar, v));
}

double hertzContactDuration(double mstar, double Estar, double Rstar, double v)
{
    return 2.943275 * hertzMaxOverlap(mstar, Estar, Rstar, v) / v;
}

// Scaled impact: overlap y in units of L, time in units of T = sqrt(m*/(k L^0.5)),
// k = 4/3 E* sqrt(R*), initial approach speed 1. The damped Hertz law becomes
//   y'' = -(y^1.5 + c y^0.25 y'),  c = sqrt(5) |beta|      (2 sqrt(5/6) sqrt(3/2) = sqrt(5))
// with no other parameter, so the realised restitution depends on |beta| alone.
// Integrated by RK4 with a fixed step; the end of contact (y = 0) is found by linear
// interpolation within the last step.
double realisedRestitution(double absBeta, bool clipped)
{
    const double c = std::sqrt(5.0) * absBeta;
    auto acc = [&](double y, double u)
    {
        if (y <= 0) return 0.0;
        const double q = std::sqrt(std::sqrt(y));
        double F = y * std::sqrt(y) + c * q * u;
        if (clipped && F < 0) F = 0;
        return -F;
    };
    const double h = 2e-4;
    double y = 0, u = 1;
    for (int n = 0; n < 1000000; ++n)
    {
        const double k1y = u, k1u = acc(y, u);
        const double k2y = u + 0.5 * h * k1u, k2u = acc(y + 0.5 * h * k1y, u + 0.5 * h * k1u);
        const double k3y = u + 0.5 * h * k2u, k3u = acc(y + 0.5 * h * k2y, u + 0.5 * h * k2u);
        const double k4y = u + h * k3u, k4u = acc(y + h * k3y, u + h * k3u);
        const double yn = y + h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
        const double un = u + h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
        if (n > 0 && yn <= 0)
        {
            const double s = y / (y - yn);     // fraction of the step at y = 0
            return -(u + s * (un - u));
        }
        y = yn;
        u = un;
    }
    return 0;   // never separated (not reached for |beta| < 1)
}

double calibratedDampingRatio(double e, bool clipped)
{
    if (!(e > 0 && e <= 1))
    {
        throw InputError("restitution calibration", "e", str(e), "0 < e <= 1");
    }
    if (e == 1) return 0;
    // The answer depends on (e, clipped) only: remember it (a bisection costs ~30 ms).
    static std::mutex lock;
    static std::map<std::pair<double, bool>, double> known;
    {
        std::lock_guard<std::mutex> g(lock);
        auto it = known.find({e, clipped});
        if (it != known.end()) return it->second;
    }
    // realisedRestitution falls monotonically with |beta|; with clipping, e = 0.1 needs
    // |beta| > 1, so the bracket is widened until it holds the root.
    double lo = 0, hi = 1;
    while (realisedRestitution(hi, clipped) > e && hi < 1e3)
    {
        lo = hi;
        hi *= 2;
    }
    for (int it = 0; it < 60 && hi - lo > 1e-12; ++it)
    {
        const double mid = 0.5 * (lo + hi);
        if (realisedRestitution(mid, clipped) > e) lo = mid;
        else hi = mid;
    }
    const double b = 0.5 * (lo + hi);
    std::lock_guard<std::mutex> g(lock);
    known[{e, clipped}] = b;
    return b;
}

} // namespace thermalDEM
