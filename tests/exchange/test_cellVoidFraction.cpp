// Particle volume to mesh cells: centre and divided mappings on a plain Cartesian grid
// (locator callback + cell volumes, as the solver will pass its mesh).
#include "thermalDEM/exchange/cellVoidFraction.hpp"

#include "thermalDEM/common/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

using namespace thermalDEM;
using namespace thermalDEM::exchange;

namespace {

constexpr double pi = 3.14159265358979323846;

// n^3 cubic cells of side h filling [x0, x0 + n h]^3; -1 outside.
struct Grid
{
    double x0, h;
    long n;
    long operator()(const Vec3& x) const
    {
        long c[3];
        for (int k = 0; k < 3; ++k)
        {
            const double s = (x[k] - x0) / h;
            if (s < 0.0 || s >= double(n)) return -1;
            c[k] = long(s);
        }
        return (c[2] * n + c[1]) * n + c[0];
    }
    std::vector<double> volumes() const { return std::vector<double>(n * n * n, h * h * h); }
};

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

} // namespace

TEST(DividedPoints, momentsOfTheScheme)
{
    const double r = 1.0;
    const auto pts = dividedPoints(r);
    ASSERT_EQ(pts.size(), 29u);
    Vec3 c{0, 0, 0};
    double m2 = 0.0;
    for (const auto& p : pts)
    {
        for (int k = 0; k < 3; ++k) c[k] += p[k] / 29.0;
        m2 += (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) / 29.0;
        EXPECT_LT(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), r);  // all inside the ball
    }
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], 0.0, 1e-15);  // symmetric set: centroid exact
    // the scheme's radii (8/29)^(1/3) r and (22/29)^(1/3) r, 14 points each: rounding only
    const double expected = 14.0 / 29.0 * (std::cbrt(64.0 / 841.0) + std::cbrt(484.0 / 841.0));
    EXPECT_NEAR(m2, expected, 1e-14);
    // a uniform ball's is 3/5 r^2; the 29 points are 1.02 % high, the price of representing each
    // shell at one radius: assert it stays within 1.5 %
    EXPECT_NEAR(m2, 0.6, 0.015 * 0.6);
}

TEST(CellMapping, latticeGivesPackingFraction)
{
    // touching spheres (d = h) on a simple cubic lattice, one per cell, centred: both mappings
    // put each whole particle in its own cell, so eps = 1 - pi/6 in every cell (rounding only).
    const double h = 1.5e-3;
    const Grid grid{0.0, h, 6};
    std::vector<Vec3> x;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
            for (int k = 0; k < 6; ++k) x.push_back({(i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h});
    const std::vector<double> r(x.size(), 0.5 * h);
    for (const char* name : {"centre", "divided"})
    {
        const CellMapping mapping = selectCellMapping(name);
        const auto map = mapping({x, r}, grid);
        const auto eps = cellVoidFraction(map, {x, r}, grid.volumes());
        for (double e : eps) ASSERT_NEAR(e, 1.0 - pi / 6.0, 1e-12) << name;
    }
}

TEST(CellMapping, volumeIsConserved)
{
    // 200 particles at arbitrary positions well inside the grid, cells about the particle size:
    // the cells receive exactly the particles' volume (weights sum to 1; rounding only)
    const Grid grid{-0.01, 1.7e-3, 12};
    std::vector<Vec3> x;
    std::vector<double> r;
    for (int i = 0; i < 200; ++i)
    {
        x.push_back({-0.008 + 0.016 * std::fmod(i * 0.6180339887, 1.0),
                     -0.008 + 0.016 * std::fmod(i * 0.4142135623, 1.0),
                     -0.008 + 0.016 * std::fmod(i * 0.7320508075, 1.0)});
        r.push_back(0.5e-3 + 0.3e-3 * std::fmod(i * 0.2360679775, 1.0));
    }
    double Vp = 0.0;
    for (double ri : r) Vp += 4.0 / 3.0 * pi * ri * ri * ri;
    for (CellMapping m : {&centre, &divided})
    {
        const auto map = m({x, r}, grid);
        for (std::size_t i = 0; i < x.size(); ++i)
        {
            double w = 0.0;
            for (std::size_t k = map.offset[i]; k < map.offset[i + 1]; ++k) w += map.weight[k];
            ASSERT_NEAR(w, 1.0, 1e-14);
        }
        EXPECT_NEAR(sum(cellSolidVolume(map, {x, r}, grid.volumes().size())), Vp, 1e-12 * Vp);
    }
}

TEST(CellMapping, dividedSplitsAParticleOnAFace)
{
    // centre a hair to the right of the face x = 0 between two cells. Exact split 1/2 : 1/2.
    // centre puts it all right; divided puts the centre, and per shell the +x point, the 4 points
    // with no x offset and the 4 diagonals with +x, on the right: 19/29 = 0.655 (exact count).
    const Grid grid{-1e-2, 1e-2, 2};
    const std::vector<Vec3> x{{1e-12, 5e-3, 5e-3}};
    const std::vector<double> r{1e-3};
    const auto vc = cellSolidVolume(centre({x, r}, grid), {x, r}, 8);
    const auto vd = cellSolidVolume(divided({x, r}, grid), {x, r}, 8);
    const double Vp = 4.0 / 3.0 * pi * 1e-9;
    const long right = grid({5e-3, 5e-3, 5e-3}), left = grid({-5e-3, 5e-3, 5e-3});
    EXPECT_NEAR(vc[right], Vp, 1e-12 * Vp);
    EXPECT_NEAR(vd[right] / Vp, 19.0 / 29.0, 1e-12);
    EXPECT_NEAR(vd[left] / Vp, 10.0 / 29.0, 1e-12);
}

TEST(CellMapping, pointsOutsideTheMeshGiveTheirShareToTheRest)
{
    // a particle whose centre is inside, 0.4 r from the mesh's face x = 0: the points beyond the
    // face are dropped and the particle's whole volume stays in the mesh
    const Grid grid{0.0, 1e-2, 1};
    const std::vector<Vec3> x{{0.4e-3, 5e-3, 5e-3}};
    const std::vector<double> r{1e-3};
    const auto map = divided({x, r}, grid);
    ASSERT_EQ(map.cell.size(), 1u);
    EXPECT_NEAR(map.weight[0], 1.0, 1e-15);
    // a particle wholly outside gets no pair
    const std::vector<Vec3> out{{-5e-3, 5e-3, 5e-3}};
    EXPECT_TRUE(divided({out, r}, grid).cell.empty());
    EXPECT_TRUE(centre({out, r}, grid).cell.empty());
}

TEST(CellMapping, partsOfTheMeshRenormalisedByTheTotalCountGiveTheWholeMap)
{
    // A particle in the corner of a 2 x 2 x 2 grid, partly outside it (x < -1e-2): mapped on
    // the whole grid, and on its two halves y < 0 and y >= 0 separately (as two ranks of a
    // decomposed case see their cells only). Each half's weights times its count of inside
    // points over the two halves' total give the whole grid's weights, to round-off.
    const Grid grid{-1e-2, 1e-2, 2};
    const std::vector<Vec3> x{{-9.5e-3, 3e-4, 5e-3}};
    const std::vector<double> r{1e-3};
    auto half = [&](bool left)
    {
        return [&grid, left](const Vec3& q) -> long
        { return (q[1] < 0.0) == left ? grid(q) : -1; };
    };
    const auto whole = divided({x, r}, grid);
    const auto a = divided({x, r}, half(true));
    const auto b = divided({x, r}, half(false));
    ASSERT_EQ(whole.inside.size(), 1u);
    EXPECT_EQ(a.inside[0] + b.inside[0], whole.inside[0]);
    EXPECT_LT(whole.inside[0], 29u);        // some points are beyond x = -1e-2
    EXPECT_GT(b.inside[0], 0u);             // and some in the other half
    std::vector<double> w(8, 0.0), wWhole(8, 0.0);
    for (const auto* m : {&a, &b})
        for (std::size_t k = 0; k < m->cell.size(); ++k)
            w[m->cell[k]] += m->weight[k] * m->inside[0] / whole.inside[0];
    for (std::size_t k = 0; k < whole.cell.size(); ++k) wWhole[whole.cell[k]] = whole.weight[k];
    for (int c = 0; c < 8; ++c) EXPECT_NEAR(w[c], wWhole[c], 1e-15) << "cell " << c;
    EXPECT_EQ(centre({x, r}, half(true)).inside[0] + centre({x, r}, half(false)).inside[0], 1u);
}

TEST(CellMapping, badInput)
{
    try
    {
        selectCellMapping("bigParticle");
        FAIL() << "unknown mapping accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.keyword(), "voidFractionModel");
        EXPECT_EQ(e.valid(), "one of (centre divided)");
    }
    const std::vector<Vec3> x{{0, 0, 0}};
    const std::vector<double> r{1e-3};
    EXPECT_THROW(centre({x, r}, [](const Vec3&) { return -5L; }), InputError);
    const auto map = centre({x, r}, [](const Vec3&) { return 0L; });
    try
    {
        cellVoidFraction(map, {x, r}, {-1.0});
        FAIL() << "negative cell volume accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.keyword(), "volume of cell 0");
        EXPECT_EQ(e.value(), "-1");
    }
}
