#include "bed.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unordered_map>

using namespace thermalDEM;

namespace settledBed {

std::vector<Sphere> load(const std::string& file)
{
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot read " + file);
    std::vector<Sphere> s;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream is(line);
        long id;
        Sphere p;
        is >> id >> p.x.x >> p.x.y >> p.x.z >> p.r;
        if (!is) throw std::runtime_error(file + ": not `id x y z radius`: " + line);
        s.push_back(p);
    }
    return s;
}

void save(const std::string& file, const std::vector<Sphere>& s, const std::string& comment)
{
    const std::string tmp = file + ".part";
    {
        std::ofstream out(tmp);
        out << comment << "# id x y z radius  [SI units: m]\n";
        char line[128];
        for (std::size_t k = 0; k < s.size(); ++k)
        {
            std::snprintf(line, sizeof line, "%zu %.17g %.17g %.17g %.17g\n", k + 1, s[k].x.x,
                          s[k].x.y, s[k].x.z, s[k].r);
            out << line;
        }
        if (!out) throw std::runtime_error("cannot write " + tmp);
    }
    if (std::rename(tmp.c_str(), file.c_str()) != 0) throw std::runtime_error("cannot write " + file);
}

double resize(std::vector<Sphere>& s, long n, double Lx)
{
    const long base = long(s.size());
    if (n <= 0 || n == base) return Lx;
    if (n < base)
    {
        std::sort(s.begin(), s.end(), [](const Sphere& a, const Sphere& b) { return a.x.z < b.x.z; });
        s.resize(std::size_t(n));
        return Lx;
    }
    const long tiles = (n + base - 1) / base;
    std::vector<Sphere> t;
    // Every other tile mirrored in x: a sphere pressed against the wall x = Lx (or 0) by an
    // overlap delta meets its own mirror image, centre to centre along x, with an overlap of
    // 2 delta. The scene's walls are of the spheres' material and not rigid, so E* is the
    // same and R* half the sphere-wall one: Hertz (F ~ E* R*^(1/2) overlap^(3/2), Johnson
    // 1985) gives twice the wall's force, and the seams ease a little. Plain copies met random
    // neighbours at the seams, and the bed lost a fifth of its contacts within 300 steps
    // (40,000 spheres: 4.47 -> 3.81 per sphere); mirrored it keeps them (4.50 -> 4.49).
    for (long k = 0; k < tiles; ++k)
        for (const auto& p : s)
            t.push_back({{k * Lx + (k % 2 ? Lx - p.x.x : p.x.x), p.x.y, p.x.z}, p.r});
    const double L = Lx * double(n) / double(base);
    s.clear();
    if (n % base == 0)
    {
        s = t;      // whole tiles: the spheres that touched a wall between two tiles now touch their mirror images
        return L;
    }
    // keep spheres that do not touch the new wall (an overlap of even 1 % of the radius would
    // be ~1e4 g of push on this soft material and blow the bed up)
    for (const auto& p : t) if (p.x.x + p.r <= L * (1 + 1e-12)) s.push_back(p);
    return L;
}

SizeRatio parseSizes(const std::string& text)
{
    SizeRatio r;
    char colon = 0;
    std::istringstream is(text);
    if (!(is >> r.a >> colon >> r.b) || colon != ':' || !is.eof() || r.a <= 0 || r.b < r.a)
        throw std::runtime_error("--sizes " + text + ": expected A:B, integers with 0 < A <= B "
                                 "(d_max/d_min = B/A), e.g. 1:2 or 1:4");
    return r;
}

double smallestDiameter(double k, double d0)
{
    if (k == 1) return d0;
    return d0 * std::cbrt(4 * (k - 1) / (std::pow(k, 4) - 1));
}

namespace {

constexpr double sceneDiameter = 1.5e-3;    // [m]
constexpr double sceneStep = 5e-6;          // [s]
constexpr int generatorVersion = 1;         // bump when the bed it makes changes
constexpr std::uint64_t seed = 20261222;

// u in [0, 1) from the top 53 bits: the same numbers on every standard library (the
// distributions of <random> are not specified bit for bit).
double uniform(std::mt19937_64& g) { return double(g() >> 11) * 0x1.0p-53; }

// Diameters uniform in number, stratified (d_k at the middle of its 1/n of the range) then
// shuffled: the solid volume is n times the mean to O(1/n^2).
std::vector<double> diameters(double dMin, double dMax, long n, std::mt19937_64& g)
{
    std::vector<double> d(static_cast<std::size_t>(n));
    for (long k = 0; k < n; ++k) d[k] = dMin + (dMax - dMin) * (k + 0.5) / double(n);
    for (long k = n - 1; k > 0; --k)
        std::swap(d[k], d[std::size_t(std::min(k, long(uniform(g) * (k + 1))))]);
    return d;
}

// Random sequential placement, largest first, without contact (gap 2 % of the smallest
// diameter), in the box from z = 0 up to a height holding the spheres at a solid fraction of
// 30 % (raised by 5 % whenever a sphere finds no place in 2000 tries).
std::vector<Sphere> place(std::vector<double> d, double Lx, double Ly, std::mt19937_64& g)
{
    std::sort(d.begin(), d.end(), std::greater<double>());
    const double dMax = d.front(), gap = 0.02 * d.back();
    double volume = 0;
    for (double x : d) volume += M_PI / 6 * x * x * x;
    double H = volume / (0.3 * Lx * Ly);
    const double cell = dMax + gap;
    const long nx = long(Lx / cell) + 1, ny = long(Ly / cell) + 1;
    std::unordered_map<long, std::vector<std::uint32_t>> grid;
    auto key = [&](long ix, long iy, long iz) { return (iz * ny + iy) * nx + ix; };
    std::vector<Sphere> s;
    s.reserve(d.size());
    for (double di : d)
    {
        const double r = 0.5 * di;
        for (int tries = 0;; ++tries)
        {
            if (tries == 2000) { H *= 1.05; tries = 0; }
            const Vec3 x{r + (Lx - di) * uniform(g), r + (Ly - di) * uniform(g), r + (H - di) * uniform(g)};
            const long ix = long(x.x / cell), iy = long(x.y / cell), iz = long(x.z / cell);
            bool free = true;
            for (long c = iz - 1; c <= iz + 1 && free; ++c)
                for (long b = iy - 1; b <= iy + 1 && free; ++b)
                    for (long a = ix - 1; a <= ix + 1 && free; ++a)
                    {
                        const auto it = grid.find(key(a, b, c));
                        if (it == grid.end()) continue;
                        for (auto k : it->second)
                        {
                            const double cut = r + s[k].r + gap;
                            if (norm2(s[k].x - x) < cut * cut) { free = false; break; }
                        }
                    }
            if (!free) continue;
            grid[key(ix, iy, iz)].push_back(std::uint32_t(s.size()));
            s.push_back({x, r});
            break;
        }
    }
    return s;
}

double rmsSpeed(const Particles& p)
{
    double sum = 0;
    for (std::size_t i = 0; i < p.nOwned; ++i) sum += norm2(p.v[i]);
    return std::sqrt(sum / double(std::max<std::size_t>(p.nOwned, 1)));
}

// Let the spheres fall and come to rest: the scene's material and walls, no conduction, and a
// drag toward still air of time scale tau = m / beta = 0.03 s (terminal speed g tau = 0.3 m/s)
// so that impacts stay slow and the bed calms in a few tau. Static equilibrium does not depend
// on the drag. Ends when the rms speed is below 2e-4 m/s, after at least 0.1 s.
std::vector<Sphere> settle(const Scene& loose)
{
    const double tau = 0.03, vRest = 2e-4, chunk = 0.01, tMin = 0.1, tMax = 2.0;
    DEMSettings set = settings(0.8 * loose.dt);     // 0.8: t_c at 0.3 m/s is 0.8 of t_c at 0.1
    set.conduction = false;
    set.maxImpactSpeed = 0.3;
    set.log = [](const std::string&) {};
    auto sys = makeSystem(loose, set);
    sys->initialise();
    const long steps = std::lround(chunk / set.dt);
    for (double t = 0;;)
    {
        sys->sortSpatially();
        const auto c = sys->coupling();
        const Particles& p = sys->view();
        for (std::size_t i = 0; i < c.n; ++i) { c.beta[i] = p.mass[i] / tau; c.uFluid[i] = Vec3{}; }
        sys->run(steps);
        t += steps * set.dt;
        const double v = rmsSpeed(sys->view());
        std::printf("  settling: t = %.2f s, rms speed %.2e m/s\n", t, v);
        std::fflush(stdout);
        if (t >= tMin && v < vRest) break;
        if (t >= tMax)
            throw std::runtime_error("the bed did not come to rest (rms speed below 2e-4 m/s) in 2 s");
    }
    sys->sortSpatially();
    const Particles& p = sys->view();
    std::vector<Sphere> s(p.nOwned);
    for (std::size_t i = 0; i < p.nOwned; ++i) s[i] = {p.x[i], p.radius[i]};
    return s;
}

} // namespace

Scene polydisperse(SizeRatio r, long n, const std::string& cacheDir)
{
    Scene s;
    const double dMin = smallestDiameter(r.k(), sceneDiameter), dMax = r.k() * dMin;
    s.dt = sceneStep * dMin / sceneDiameter;
    std::ostringstream name;
    name << cacheDir << "/sizes" << r.a << "x" << r.b << "-n" << n << "-seed" << seed << "-v"
         << generatorVersion << ".txt";
    const std::string file = name.str();
    std::ifstream cached(file);
    if (cached)
    {
        s.spheres = load(file);
        std::printf("settled bed (cached): %s\n", file.c_str());
        return s;
    }
    std::printf("settling a bed of %ld spheres, d %.4g to %.4g mm (sizes %s), once; cached in %s\n",
                n, 1e3 * dMin, 1e3 * dMax, r.text().c_str(), file.c_str());
    std::mt19937_64 g(seed);
    s.spheres = place(diameters(dMin, dMax, n, g), s.Lx, s.Ly, g);
    s.spheres = settle(s);
    ::mkdir(cacheDir.c_str(), 0755);
    std::ostringstream comment;
    comment << "# settledBed polydisperse bed: " << n << " spheres, diameters uniform in number on ["
            << dMin << ", " << dMax << "] m (sizes " << r.text() << "), seed " << seed
            << ", generator v" << generatorVersion << ", settled by libthermalDEM\n";
    save(file, s.spheres, comment.str());
    return s;
}

BedCheck check(const Scene& s)
{
    BedCheck c;
    c.dMin = 1e300;
    double rMax = 0;
    for (const auto& p : s.spheres)
    {
        c.dMin = std::min(c.dMin, 2 * p.r);
        c.dMax = std::max(c.dMax, 2 * p.r);
        rMax = std::max(rMax, p.r);
        c.top = std::max(c.top, p.x.z + p.r);
        c.solidVolume += 4 * M_PI / 3 * p.r * p.r * p.r;
        const double gaps[] = {p.x.z, p.x.x, s.Lx - p.x.x, p.x.y, s.Ly - p.x.y};
        for (double h : gaps) c.wallOverlap = std::max(c.wallOverlap, (p.r - h) / p.r);
    }
    // all pairs closer than r_i + r_j, by cells 2 r_max wide (independent of the library's search)
    const double cell = 2 * rMax;
    std::unordered_map<long, std::vector<std::uint32_t>> grid;
    const long nx = long(s.Lx / cell) + 3, ny = long(s.Ly / cell) + 3;
    auto ix = [&](double v) { return long(std::floor(v / cell)) + 1; };
    auto key = [&](long a, long b, long z) { return (z * ny + b) * nx + a; };
    for (std::uint32_t k = 0; k < s.spheres.size(); ++k)
        grid[key(ix(s.spheres[k].x.x), ix(s.spheres[k].x.y), ix(s.spheres[k].x.z))].push_back(k);
    long contacts = 0;
    for (std::uint32_t k = 0; k < s.spheres.size(); ++k)
    {
        const Sphere& p = s.spheres[k];
        const long a0 = ix(p.x.x), b0 = ix(p.x.y), z0 = ix(p.x.z);
        for (long z = z0 - 1; z <= z0 + 1; ++z)
            for (long b = b0 - 1; b <= b0 + 1; ++b)
                for (long a = a0 - 1; a <= a0 + 1; ++a)
                {
                    const auto it = grid.find(key(a, b, z));
                    if (it == grid.end()) continue;
                    for (auto m : it->second)
                    {
                        if (m <= k) continue;
                        const Sphere& q = s.spheres[m];
                        const double overlap = p.r + q.r - std::sqrt(norm2(q.x - p.x));
                        if (overlap <= 0) continue;
                        ++contacts;
                        c.pairOverlap = std::max(c.pairOverlap, overlap / std::min(p.r, q.r));
                    }
                }
    }
    c.contactsPerSphere = 2.0 * double(contacts) / double(std::max<std::size_t>(s.spheres.size(), 1));
    return c;
}

} // namespace settledBed
