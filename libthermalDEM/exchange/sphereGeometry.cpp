#include "exchange/sphereGeometry.hpp"

#include "common/error.hpp"
#include "exchange/inputChecks.hpp"

#include <algorithm>
#include <cmath>

namespace thermalDEM {
namespace exchange {

namespace {

constexpr double pi = 3.14159265358979323846;

double dot(const Vector& a, const Vector& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Distance from x to the wall, positive on the fluid side, and the unit normal.
double signedDistance(const Vector& x, const WallPlane& w, Vector& n)
{
    const double len = std::sqrt(dot(w.normal, w.normal));
    if (!(len > 0.0) || !std::isfinite(len))
    {
        throw InputError("WallPlane", "normal", "(" + str(w.normal[0]) + " " + str(w.normal[1])
                         + " " + str(w.normal[2]) + ")", "a non-zero finite vector");
    }
    n = {w.normal[0] / len, w.normal[1] / len, w.normal[2] / len};
    const Vector dx{x[0] - w.point[0], x[1] - w.point[1], x[2] - w.point[2]};
    return dot(n, dx);
}

// Area of the part of a disc of radius rho with signed coordinate z < -q along a direction.
double segmentArea(double rho, double q)
{
    if (q >= rho) return 0.0;
    if (q <= -rho) return pi * rho * rho;
    return rho * rho * std::acos(q / rho) - q * std::sqrt(rho * rho - q * q);
}

// Volume of the sphere (radius R) beyond wall 1 (t = -n1.y > h1) and beyond wall 2
// (n2.y < -h2), y measured from the centre. cosTheta = n1.n2.
double doublyCutVolume(double R, double h1, double h2, double cosTheta)
{
    const double s2 = 1.0 - cosTheta * cosTheta;
    if (s2 < 1e-24)
    {
        if (cosTheta > 0.0) return sphericalCapVolume(R, R - std::max(h1, h2));  // same side
        // opposite normals: beyond both is h1 < t < -h2
        return std::max(0.0, sphericalCapVolume(R, R - h1) - sphericalCapVolume(R, R + h2));
    }
    const double s = std::sqrt(s2);
    const double t0 = std::max(h1, -R), t1 = R;
    if (t0 >= t1) return 0.0;
    // slice at t: disc radius rho = sqrt(R^2 - t^2); beyond wall 2 where the in-plane coordinate
    // along n2's perpendicular part is < (t cosTheta - h2)/s, i.e. q = (h2 - t cosTheta)/s
    auto area = [&](double t) {
        const double rho = std::sqrt(std::max(0.0, R * R - t * t));
        return segmentArea(rho, (h2 - t * cosTheta) / s);
    };
    // adaptive Simpson on [t0, t1]
    const double tol = 1e-10 * ballVolume(R);
    struct Seg { double a, b, fa, fm, fb, whole, tol; int depth; };
    auto simpson = [](double a, double b, double fa, double fm, double fb) {
        return (b - a) / 6.0 * (fa + 4.0 * fm + fb);
    };
    double total = 0.0;
    std::vector<Seg> stack;
    {
        const double fa = area(t0), fb = area(t1), fm = area(0.5 * (t0 + t1));
        stack.push_back({t0, t1, fa, fm, fb, simpson(t0, t1, fa, fm, fb), tol, 0});
    }
    while (!stack.empty())
    {
        const Seg g = stack.back();
        stack.pop_back();
        const double m = 0.5 * (g.a + g.b);
        const double flm = area(0.5 * (g.a + m)), frm = area(0.5 * (m + g.b));
        const double left = simpson(g.a, m, g.fa, flm, g.fm);
        const double right = simpson(m, g.b, g.fm, frm, g.fb);
        const double err = left + right - g.whole;
        if (g.depth >= 40 || std::abs(err) <= 15.0 * g.tol)
        {
            total += left + right + err / 15.0;
        }
        else
        {
            stack.push_back({g.a, m, g.fa, flm, g.fm, left, 0.5 * g.tol, g.depth + 1});
            stack.push_back({m, g.b, g.fm, frm, g.fb, right, 0.5 * g.tol, g.depth + 1});
        }
    }
    return total;
}

} // namespace

SphereSet::SphereSet(const std::vector<Vector>& c, const std::vector<double>& r)
:
    centre(c.data()), radius(r.data()), n(c.size())
{
    if (c.size() != r.size())
    {
        throw InputError("SphereSet", "radius", "a list of " + str(r.size()) + " radii",
                         "one radius per centre (" + str(c.size()) + ")");
    }
}

double ballVolume(double R)
{
    return 4.0 / 3.0 * pi * R * R * R;
}

double sphericalCapVolume(double R, double h)
{
    h = std::min(std::max(h, 0.0), 2.0 * R);
    return pi * h * h * (3.0 * R - h) / 3.0;
}

double sphereSphereIntersectionVolume(double R, double r, double c)
{
    if (c >= R + r) return 0.0;
    if (c <= std::abs(R - r)) return ballVolume(std::min(R, r));
    const double a = R + r - c;
    return pi * a * a * (c * c + 2.0 * c * r - 3.0 * r * r + 2.0 * c * R + 6.0 * r * R
                         - 3.0 * R * R) / (12.0 * c);
}

double clippedSphereVolume(const Vector& x, double R, const std::vector<WallPlane>& walls)
{
    requirePositive("clippedSphereVolume", "radius", R);
    double V = ballVolume(R);
    std::vector<double> h;
    std::vector<Vector> n;
    for (const WallPlane& w : walls)
    {
        Vector nw;
        const double d = signedDistance(x, w, nw);
        if (d >= R) continue;  // the wall does not cut this sphere
        h.push_back(d);
        n.push_back(nw);
        V -= sphericalCapVolume(R, R - d);
    }
    for (std::size_t i = 0; i < h.size(); ++i)
    {
        for (std::size_t j = i + 1; j < h.size(); ++j)
        {
            V += doublyCutVolume(R, h[i], h[j], dot(n[i], n[j]));
        }
    }
    return std::max(V, 0.0);
}

} // namespace exchange
} // namespace thermalDEM
