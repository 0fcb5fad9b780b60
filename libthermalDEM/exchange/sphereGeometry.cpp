#include "thermalDEM/exchange/sphereGeometry.hpp"

#include "thermalDEM/common/error.hpp"
#include "thermalDEM/exchange/inputChecks.hpp"

#include <algorithm>
#include <cmath>

namespace thermalDEM {
namespace exchange {

namespace {

constexpr double pi = 3.14159265358979323846;

// Distance from x to the wall, positive on the fluid side, and the unit normal.
double signedDistance(const Vec3& x, const HalfSpace& w, Vec3& n)
{
    const double len = std::sqrt(dot(w.normal, w.normal));
    if (!(len > 0.0) || !std::isfinite(len))
    {
        throw InputError("HalfSpace", "normal", "(" + str(w.normal[0]) + " " + str(w.normal[1])
                         + " " + str(w.normal[2]) + ")", "a non-zero finite vector");
    }
    n = {w.normal[0] / len, w.normal[1] / len, w.normal[2] / len};
    const Vec3 dx{x[0] - w.point[0], x[1] - w.point[1], x[2] - w.point[2]};
    return dot(n, dx);
}

// Integral of f over [a, b] by adaptive Simpson to an absolute tolerance tol (f continuous).
template<class F>
double integrate(F f, double a, double b, double tol)
{
    struct Seg { double a, b, fa, fm, fb, whole, tol; int depth; };
    auto simpson = [](double a, double b, double fa, double fm, double fb) {
        return (b - a) / 6.0 * (fa + 4.0 * fm + fb);
    };
    double total = 0.0;
    std::vector<Seg> stack;
    {
        const double fa = f(a), fb = f(b), fm = f(0.5 * (a + b));
        stack.push_back({a, b, fa, fm, fb, simpson(a, b, fa, fm, fb), tol, 0});
    }
    while (!stack.empty())
    {
        const Seg g = stack.back();
        stack.pop_back();
        const double m = 0.5 * (g.a + g.b);
        const double flm = f(0.5 * (g.a + m)), frm = f(0.5 * (m + g.b));
        const double left = simpson(g.a, m, g.fa, flm, g.fm);
        const double right = simpson(m, g.b, g.fm, frm, g.fb);
        const double err = left + right - g.whole;
        // at least 16 panels, so that a region narrow in t cannot hide between the first samples
        if (g.depth >= 40 || (g.depth >= 4 && std::abs(err) <= 15.0 * g.tol))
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

struct Point2 { double a, b; };

double cross(const Point2& p, const Point2& q) { return p.a * q.b - p.b * q.a; }

// Signed area of the disc |y| <= rho (centre at the origin) intersected with the triangle
// (origin, p, q): the segment is split at the circle; pieces inside add a triangle, pieces
// outside a circular sector.
double discTriangleArea(double rho, const Point2& p, const Point2& q)
{
    const Point2 d{q.a - p.a, q.b - p.b};
    const double A = d.a * d.a + d.b * d.b;
    if (A == 0.0) return 0.0;
    const double B = 2.0 * (p.a * d.a + p.b * d.b), C = p.a * p.a + p.b * p.b - rho * rho;
    double s[4] = {0.0, 0.0, 0.0, 1.0};
    int ns = 1;
    const double disc = B * B - 4.0 * A * C;
    if (disc > 0.0)
    {
        const double r = std::sqrt(disc);
        for (double si : {(-B - r) / (2.0 * A), (-B + r) / (2.0 * A)})
        {
            if (si > 0.0 && si < 1.0) s[ns++] = si;
        }
    }
    s[ns++] = 1.0;
    double area = 0.0;
    for (int k = 0; k + 1 < ns; ++k)
    {
        const Point2 u{p.a + s[k] * d.a, p.b + s[k] * d.b};
        const Point2 v{p.a + s[k + 1] * d.a, p.b + s[k + 1] * d.b};
        const double sm = 0.5 * (s[k] + s[k + 1]);
        const Point2 m{p.a + sm * d.a, p.b + sm * d.b};
        if (m.a * m.a + m.b * m.b <= rho * rho)
        {
            area += 0.5 * cross(u, v);
        }
        else
        {
            area += 0.5 * rho * rho * std::atan2(cross(u, v), u.a * v.a + u.b * v.b);
        }
    }
    return area;
}

// Keep the part of the convex polygon where alpha a + beta b >= gamma (Sutherland-Hodgman).
std::vector<Point2> clip(const std::vector<Point2>& poly, double alpha, double beta, double gamma)
{
    std::vector<Point2> out;
    const std::size_t n = poly.size();
    for (std::size_t k = 0; k < n; ++k)
    {
        const Point2& P = poly[k];
        const Point2& Q = poly[(k + 1) % n];
        const double fP = alpha * P.a + beta * P.b - gamma;
        const double fQ = alpha * Q.a + beta * Q.b - gamma;
        if (fP >= 0.0) out.push_back(P);
        if ((fP >= 0.0) != (fQ >= 0.0))
        {
            const double s = fP / (fP - fQ);
            out.push_back({P.a + s * (Q.a - P.a), P.b + s * (Q.b - P.b)});
        }
    }
    return out;
}

// Volume of the sphere (radius R, centre at the origin) on the fluid side n_k . y >= -h_k of
// every wall k, by slices normal to n_0: each slice is a disc cut by half-planes (a convex
// polygon), whose area is exact; the slices are integrated by adaptive Simpson.
double slicedVolume(double R, const std::vector<double>& h, const std::vector<Vec3>& n)
{
    const Vec3& e3 = n[0];
    const Vec3 t0 = std::abs(e3[0]) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
    Vec3 e1{e3[1] * t0[2] - e3[2] * t0[1], e3[2] * t0[0] - e3[0] * t0[2],
              e3[0] * t0[1] - e3[1] * t0[0]};
    const double l1 = std::sqrt(dot(e1, e1));
    e1 = {e1[0] / l1, e1[1] / l1, e1[2] / l1};
    const Vec3 e2{e3[1] * e1[2] - e3[2] * e1[1], e3[2] * e1[0] - e3[0] * e1[2],
                    e3[0] * e1[1] - e3[1] * e1[0]};
    const double tLo = std::max(-R, -h[0]);
    if (tLo >= R) return 0.0;
    auto area = [&](double t) {
        const double rho = std::sqrt(std::max(0.0, R * R - t * t));
        if (rho == 0.0) return 0.0;
        const double L = 1.5 * rho;
        std::vector<Point2> poly{{-L, -L}, {L, -L}, {L, L}, {-L, L}};
        for (std::size_t k = 1; k < h.size() && !poly.empty(); ++k)
        {
            const double alpha = dot(n[k], e1), beta = dot(n[k], e2);
            const double gamma = -h[k] - dot(n[k], e3) * t;
            if (alpha * alpha + beta * beta < 1e-24)
            {
                if (gamma > 0.0) return 0.0;  // this wall is parallel to the slice: all or none
                continue;
            }
            poly = clip(poly, alpha, beta, gamma);
        }
        double A = 0.0;
        for (std::size_t k = 0; k < poly.size(); ++k)
        {
            A += discTriangleArea(rho, poly[k], poly[(k + 1) % poly.size()]);
        }
        return std::max(A, 0.0);
    };
    return integrate(area, tLo, R, 1e-10 * ballVolume(R));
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
    return integrate(area, t0, t1, 1e-10 * ballVolume(R));
}

} // namespace

SphereSet::SphereSet(const std::vector<Vec3>& c, const std::vector<double>& r)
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

double clippedSphereVolume(const Vec3& x, double R, const std::vector<HalfSpace>& walls)
{
    requirePositive("clippedSphereVolume", "radius", R);
    double V = ballVolume(R);
    std::vector<double> h;
    std::vector<Vec3> n;
    for (const HalfSpace& w : walls)
    {
        Vec3 nw;
        const double d = signedDistance(x, w, nw);
        if (d >= R) continue;  // the wall does not cut this sphere
        h.push_back(d);
        n.push_back(nw);
        V -= sphericalCapVolume(R, R - d);
    }
    if (h.size() >= 3) return slicedVolume(R, h, n);
    if (h.size() == 2) V += doublyCutVolume(R, h[0], h[1], dot(n[0], n[1]));
    return std::max(V, 0.0);
}

} // namespace exchange
} // namespace thermalDEM
