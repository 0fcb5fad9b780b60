// REV void fraction: sphere geometry, one particle, a simple cubic lattice, a wall-cut
// particle, random packs against Monte Carlo, the cell list against brute force, bad input.
#include "thermalDEM/exchange/revVoidFraction.hpp"
#include "thermalDEM/exchange/particleVoidFraction.hpp"

#include "thermalDEM/common/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace thermalDEM;
using namespace thermalDEM::exchange;

namespace {

constexpr double pi = 3.14159265358979323846;

double dist(const Vec3& a, const Vec3& b)
{
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1])
                     + (a[2] - b[2]) * (a[2] - b[2]));
}

} // namespace

TEST(SphereGeometry, lensAndCapClosedForms)
{
    const double r = 0.7;
    // equal spheres: V = pi (4r + c)(2r - c)^2 / 12 (the general formula with R = r, by hand)
    for (double c : {0.1, 0.5, 1.0, 1.3})
    {
        const double e = pi * (4 * r + c) * (2 * r - c) * (2 * r - c) / 12.0;
        EXPECT_NEAR(sphereSphereIntersectionVolume(r, r, c), e, 1e-14);  // rounding only
    }
    // continuity at internal tangency c = R - r (lens -> small ball) and c = R + r (-> 0)
    const double R = 2.0;
    EXPECT_NEAR(sphereSphereIntersectionVolume(R, r, R - r + 1e-9), ballVolume(r), 1e-8);
    EXPECT_NEAR(sphereSphereIntersectionVolume(R, r, R + r - 1e-9), 0.0, 1e-8);
    // symmetric in R and r
    EXPECT_NEAR(sphereSphereIntersectionVolume(R, r, 1.9), sphereSphereIntersectionVolume(r, R, 1.9),
                1e-13);
    // cap of height R is half the ball; of height 2R the ball
    EXPECT_NEAR(sphericalCapVolume(R, R), 0.5 * ballVolume(R), 1e-13);
    EXPECT_NEAR(sphericalCapVolume(R, 2 * R), ballVolume(R), 1e-13);
}

TEST(SphereGeometry, clippedByWallsAnalytic)
{
    const Vec3 o{0.0, 0.0, 0.0};
    const double R = 1.0, V = ballVolume(R);
    // one wall at distance 0.3 below the centre: ball minus a cap of height 0.7 (exact)
    EXPECT_NEAR(clippedSphereVolume(o, R, {{{0, 0, -0.3}, {0, 0, 1}}}),
                V - sphericalCapVolume(R, 0.7), 1e-13);
    // two perpendicular walls through the centre: a quarter ball (pair term integrated to 1e-10)
    EXPECT_NEAR(clippedSphereVolume(o, R, {{o, {1, 0, 0}}, {o, {0, 0, 2}}}), V / 4, 1e-9 * V);
    // two walls through the centre with normals 60 deg apart: a wedge of dihedral angle 120 deg
    const double c60 = 0.5, s60 = std::sqrt(3.0) / 2;
    EXPECT_NEAR(clippedSphereVolume(o, R, {{o, {1, 0, 0}}, {o, {c60, s60, 0}}}), V / 3, 1e-9 * V);
    // two parallel walls facing each other (a slit 0.2 below, 0.5 above): disjoint caps
    EXPECT_NEAR(clippedSphereVolume(o, R, {{{0, 0, -0.2}, {0, 0, 1}}, {{0, 0, 0.5}, {0, 0, -1}}}),
                V - sphericalCapVolume(R, 0.8) - sphericalCapVolume(R, 0.5), 1e-13);
}

TEST(SphereGeometry, twoWallsOffCentreAgainstMonteCarlo)
{
    // walls x = -0.4 and y = -0.6 (fluid at larger x, y) cut a unit ball; their caps overlap.
    const Vec3 o{0.0, 0.0, 0.0};
    const std::vector<HalfSpace> walls{{{-0.4, 0, 0}, {1, 0, 0}}, {{0, -0.6, 0}, {0, 1, 0}}};
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int n = 2000000;
    int in = 0;
    for (int k = 0; k < n; ++k)
    {
        const double x = u(gen), y = u(gen), z = u(gen);
        if (x * x + y * y + z * z <= 1.0 && x >= -0.4 && y >= -0.6) ++in;
    }
    const double p = double(in) / n, mc = 8.0 * p, se = 8.0 * std::sqrt(p * (1 - p) / n);
    // 4 standard errors of the MC estimate (fixed seed; 6e-5 of a chance to fail at random)
    EXPECT_NEAR(clippedSphereVolume(o, 1.0, walls), mc, 4.0 * se);
    // and it differs from subtracting the two caps alone by more than that: the pair term matters
    const double capsOnly = ballVolume(1.0) - sphericalCapVolume(1.0, 0.6) - sphericalCapVolume(1.0, 0.4);
    EXPECT_GT(std::abs(capsOnly - mc), 10.0 * se);
}

TEST(SphereGeometry, threeAndFourWalls)
{
    const Vec3 o{0.0, 0.0, 0.0};
    const double V = ballVolume(1.0);
    // three orthogonal walls through the centre: an octant (slices integrated to 1e-10)
    EXPECT_NEAR(clippedSphereVolume(o, 1.0, {{o, {1, 0, 0}}, {o, {0, 1, 0}}, {o, {0, 0, 1}}}),
                V / 8, 1e-9 * V);
    // the seed's slab near its bottom corner, scaled to a unit REV: front and back walls
    // 1/3 apart (1.5 mm slab, REV 4.5 mm), a side wall at 0.25 and the bottom at 0.2 from the
    // centre. Against Monte Carlo (2e6 points, 4 standard errors).
    const std::vector<HalfSpace> walls{{{0, -1.0 / 6, 0}, {0, 1, 0}}, {{0, 1.0 / 6, 0}, {0, -1, 0}},
                                       {{-0.25, 0, 0}, {1, 0, 0}}, {{0, 0, -0.2}, {0, 0, 1}}};
    std::mt19937_64 gen(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int n = 2000000;
    int in = 0;
    for (int k = 0; k < n; ++k)
    {
        const double x = u(gen), y = u(gen), z = u(gen);
        if (x * x + y * y + z * z <= 1.0 && std::abs(y) <= 1.0 / 6 && x >= -0.25 && z >= -0.2) ++in;
    }
    const double p = double(in) / n;
    EXPECT_NEAR(clippedSphereVolume(o, 1.0, walls), 8.0 * p, 4.0 * 8.0 * std::sqrt(p * (1 - p) / n));
}

TEST(REVVoidFraction, oneParticleAlone)
{
    const std::vector<Vec3> x{{0.1, 0.2, 0.3}};
    const std::vector<double> r{0.75e-3};
    const double R = 3e-3;
    const auto eps = revVoidFraction({x, r}, {R});
    EXPECT_NEAR(eps[0], 1.0 - std::pow(r[0] / R, 3), 1e-14);  // analytic, rounding only
}

TEST(REVVoidFraction, simpleCubicLattice)
{
    // touching spheres d = a on a simple cubic lattice: solid fraction pi/6 = 0.5236.
    // A ball of radius R centred on a lattice point sees phi + sum_k phi_k w(kR) over reciprocal
    // vectors k != 0, with phi_k = phi 3 j1(k a/2)/(k a/2) and w(y) = 3 (sin y - y cos y)/y^3.
    // The 6 shortest, |k| = 2 pi/a, give 6 * 0.159 * 3/(2 pi R/a)^2 = 1.1e-3 at R = 8a (the
    // next shells, < 2e-4 together): so the REV porosity is within 2e-3 of 1 - pi/6, and
    // within 6e-3 at R = 4a (leading term 4.5e-3).
    const double a = 1.5e-3;
    for (double Ra : {4.0, 8.0})
    {
        const int M = int(Ra) + 2;
        std::vector<Vec3> x;
        for (int i = -M; i <= M; ++i)
            for (int j = -M; j <= M; ++j)
                for (int k = -M; k <= M; ++k) x.push_back({i * a, j * a, k * a});
        const std::vector<double> r(x.size(), 0.5 * a);
        const auto eps = revVoidFraction({x, r}, {Ra * a});
        const std::size_t mid = x.size() / 2;  // the lattice point (0, 0, 0)
        ASSERT_NEAR(dist(x[mid], {0, 0, 0}), 0.0, 1e-15);
        const double tol = Ra == 8.0 ? 2e-3 : 6e-3;
        EXPECT_NEAR(eps[mid], 1.0 - pi / 6.0, tol) << "R/a = " << Ra;
        std::printf("simple cubic, R = %g a: eps = %.6f, 1 - pi/6 = %.6f, diff %.2e\n", Ra,
                    eps[mid], 1.0 - pi / 6.0, eps[mid] - (1.0 - pi / 6.0));
    }
}

TEST(REVVoidFraction, particleCutByWall)
{
    const double r = 0.75e-3, R = 3e-3;
    const std::vector<double> rad{r};
    const std::vector<HalfSpace> wall{{{0, 0, 0}, {0, 0, 1}}};
    // resting on the wall (centre at z = r): REV loses a cap of height R - r, particle whole
    {
        const std::vector<Vec3> x{{0, 0, r}};
        const double e = 1.0 - ballVolume(r) / (ballVolume(R) - sphericalCapVolume(R, R - r));
        EXPECT_NEAR(revVoidFraction({x, rad}, {R}, wall)[0], e, 1e-13);  // exact formulas
    }
    // overlapping the wall by 10 % of r (particle wholly inside the REV): exact both ways
    {
        const double z = 0.9 * r;
        const std::vector<Vec3> x{{0, 0, z}};
        const double e = 1.0 - (ballVolume(r) - sphericalCapVolume(r, r - z))
                             / (ballVolume(R) - sphericalCapVolume(R, R - z));
        EXPECT_NEAR(revVoidFraction({x, rad}, {R}, wall)[0], e, 1e-13);
    }
    // far from the wall (z > R) nothing is clipped
    {
        const std::vector<Vec3> x{{0, 0, 1.1 * R}};
        EXPECT_NEAR(revVoidFraction({x, rad}, {R}, wall)[0], 1.0 - std::pow(r / R, 3), 1e-14);
    }
}

namespace {

// Random sequential addition of non-overlapping spheres, radii uniform in [rMin, rMax], centres
// at least r from the faces of the box [0, L]^3, until nTarget placed or too many misses.
void randomPack(double L, double rMin, double rMax, std::size_t nTarget, unsigned seed,
                std::vector<Vec3>& x, std::vector<double>& r)
{
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int tries = 0; tries < 2000000 && x.size() < nTarget; ++tries)
    {
        const double ri = rMin + (rMax - rMin) * u(gen);
        const Vec3 xi{ri + (L - 2 * ri) * u(gen), ri + (L - 2 * ri) * u(gen),
                        ri + (L - 2 * ri) * u(gen)};
        bool ok = true;
        for (std::size_t j = 0; j < x.size() && ok; ++j) ok = dist(xi, x[j]) >= ri + r[j];
        if (ok)
        {
            x.push_back(xi);
            r.push_back(ri);
        }
    }
}

// Monte Carlo porosity of the REV of particle i on the fluid side of the walls, with its
// standard error.
void monteCarlo(const std::vector<Vec3>& x, const std::vector<double>& r, std::size_t i,
                double R, const std::vector<HalfSpace>& walls, int n, unsigned seed, double& eps,
                double& se)
{
    std::vector<std::size_t> near;
    for (std::size_t j = 0; j < x.size(); ++j)
        if (dist(x[i], x[j]) < R + r[j]) near.push_back(j);
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> u(-R, R);
    long in = 0, solid = 0;
    for (int k = 0; k < n; ++k)
    {
        const Vec3 p{x[i][0] + u(gen), x[i][1] + u(gen), x[i][2] + u(gen)};
        if (dist(p, x[i]) > R) continue;
        bool fluid = true;
        for (const HalfSpace& w : walls)
        {
            fluid = fluid && w.normal[0] * (p[0] - w.point[0]) + w.normal[1] * (p[1] - w.point[1])
                           + w.normal[2] * (p[2] - w.point[2]) >= 0.0;
        }
        if (!fluid) continue;
        ++in;
        for (std::size_t j : near)
        {
            if (dist(p, x[j]) < r[j])
            {
                ++solid;
                break;
            }
        }
    }
    const double phi = double(solid) / double(in);
    eps = 1.0 - phi;
    se = std::sqrt(phi * (1.0 - phi) / double(in));
}

} // namespace

TEST(REVVoidFraction, randomPacksAgainstMonteCarlo)
{
    // polydisperse pack (r 0.5 .. 0.9 mm) in a 15 mm box, solid fraction about 0.3, REV 3 mm
    const double L = 15e-3, R = 3e-3;
    std::vector<Vec3> x;
    std::vector<double> r;
    randomPack(L, 0.5e-3, 0.9e-3, 1400, 11, x, r);
    ASSERT_GT(x.size(), 800u);
    const std::vector<HalfSpace> walls{{{0, 0, 0}, {1, 0, 0}}, {{0, 0, 0}, {0, 0, 1}}};
    const std::vector<HalfSpace> box{{{0, 0, 0}, {1, 0, 0}}, {{0, 0, 0}, {0, 1, 0}},
                                     {{0, 0, 0}, {0, 0, 1}}};
    const auto epsFree = revVoidFraction({x, r}, {R});
    const auto epsWall = revVoidFraction({x, r}, {R}, walls);
    const auto epsBox = revVoidFraction({x, r}, {R}, box);
    // particles to check: the one closest to the x = z = 0 edge, one near the z = 0 wall only,
    // and three in the bulk; with three walls, the one closest to the corner
    std::vector<std::size_t> pick;
    std::size_t edge = 0, wall = 0, corner = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        if (std::hypot(x[i][0], x[i][2]) < std::hypot(x[edge][0], x[edge][2])) edge = i;
        if (std::hypot(x[i][0], x[i][1], x[i][2]) < std::hypot(x[corner][0], x[corner][1], x[corner][2]))
            corner = i;
        if (x[i][0] > 0.5 * L && x[i][2] < x[wall][2] + (x[wall][0] > 0.5 * L ? 0.0 : 1.0)) wall = i;
    }
    pick.push_back(edge);
    pick.push_back(wall);
    for (std::size_t i = 0, found = 0; i < x.size() && found < 3; ++i)
    {
        bool bulk = true;
        for (int k = 0; k < 3; ++k) bulk = bulk && x[i][k] > R + 1e-3 && x[i][k] < L - R - 1e-3;
        if (bulk) { pick.push_back(i); ++found; }
    }
    int seed = 100;
    for (std::size_t i : pick)
    {
        double eMC, se;
        // 4 standard errors: fixed seeds, each check has a 6e-5 chance to fail at random
        monteCarlo(x, r, i, R, walls, 400000, seed++, eMC, se);
        EXPECT_NEAR(epsWall[i], eMC, 4.0 * se) << "particle " << i << " with walls";
        monteCarlo(x, r, i, R, {}, 400000, seed++, eMC, se);
        EXPECT_NEAR(epsFree[i], eMC, 4.0 * se) << "particle " << i << " without walls";
        std::printf("particle %zu at (%.2f %.2f %.2f) mm: eps %.4f (walls %.4f), MC +- %.1e\n",
                    i, x[i][0] * 1e3, x[i][1] * 1e3, x[i][2] * 1e3, epsFree[i], epsWall[i], se);
    }
    double eMC, se;
    monteCarlo(x, r, corner, R, box, 400000, seed++, eMC, se);
    EXPECT_NEAR(epsBox[corner], eMC, 4.0 * se) << "particle " << corner << " in the corner";
    std::printf("corner particle %zu at (%.2f %.2f %.2f) mm: eps %.4f, MC %.4f +- %.1e\n", corner,
                x[corner][0] * 1e3, x[corner][1] * 1e3, x[corner][2] * 1e3, epsBox[corner], eMC, se);
}

TEST(REVVoidFraction, cellListMatchesBruteForce)
{
    const double L = 12e-3, R = 2.5e-3;
    std::vector<Vec3> x;
    std::vector<double> r;
    randomPack(L, 0.4e-3, 0.8e-3, 900, 3, x, r);
    const auto eps = revVoidFraction({x, r}, {R});
    double worst = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        double Vs = 0.0;
        for (std::size_t j = 0; j < x.size(); ++j)
            Vs += sphereSphereIntersectionVolume(R, r[j], dist(x[i], x[j]));
        worst = std::max(worst, std::abs(eps[i] - (1.0 - Vs / ballVolume(R))));
    }
    EXPECT_LT(worst, 1e-12);  // same sums in another order: rounding only
}

TEST(REVVoidFraction, badInput)
{
    const std::vector<Vec3> x{{0, 0, 0}, {1e-3, 0, 0}};
    try
    {
        revVoidFraction({x, std::vector<double>{0.5e-3, -0.5e-3}}, {3e-3});
        FAIL() << "negative radius accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.keyword(), "radius of particle 1");
        EXPECT_EQ(e.value(), "-0.0005");
    }
    try
    {
        revVoidFraction({x, std::vector<double>{0.5e-3, 0.5e-3}}, {0.4e-3});
        FAIL() << "REV smaller than a particle accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.keyword(), "REVradius");
        EXPECT_EQ(e.value(), "0.0004");
    }
    EXPECT_THROW(revVoidFraction({x, std::vector<double>{0.5e-3}}, {3e-3}), InputError);
    EXPECT_THROW(revVoidFraction({x, std::vector<double>{0.5e-3, 0.5e-3}}, {3e-3},
                                 {{{0, 0, 0}, {0, 0, 0}}}), InputError);  // zero wall normal
}

TEST(REVVoidFraction, selectedByNameWithARequiredRadius)
{
    const auto& s = particleVoidFractions();
    EXPECT_EQ(s.names(), "(REV cell)");
    EXPECT_EQ(s.select("cell"), ParticleVoidFraction::cell);
    EXPECT_EQ(s.select("REV"), ParticleVoidFraction::REV);
    EXPECT_THROW(s.read("REV", {}), InputError);                // radius has no default
    const REVCoeffs c = assign(REVCoeffs::fields(), s.read("REV", {{"radius", 3e-3}}));
    EXPECT_EQ(c.radius, 3e-3);
    EXPECT_THROW(s.select("rev"), InputError);
}
