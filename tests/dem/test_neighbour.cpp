// The neighbour search finds exactly the pairs closer than r_i + r_j + skin, on polydisperse
// beds (the grid's cells are sized by the largest sphere, so a small sphere sees many
// candidates): checked against the O(N^2) search of every pair.
#include "thermalDEM/dem/neighbour.hpp"
#include "thermalDEM/dem/particles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>

using namespace thermalDEM;

namespace {

using PairSet = std::set<std::pair<std::int64_t, std::int64_t>>;

// n spheres, radii uniform on [r, k r], centres uniform in a box holding them at a solid
// fraction of about 0.4 (overlaps allowed: the search does not care), the last nGhost of
// them ghosts; gids shuffled so that storage order and gid order differ.
Particles randomBed(int n, int nGhost, double r, double k, unsigned seed)
{
    std::mt19937_64 g(seed);
    auto u = [&g]() { return double(g() >> 11) * 0x1.0p-53; };
    std::vector<double> radius(n);
    double volume = 0;
    for (auto& x : radius)
    {
        x = r * (1 + (k - 1) * u());
        volume += 4 * M_PI / 3 * x * x * x;
    }
    const double L = std::cbrt(volume / 0.4);
    std::vector<std::int64_t> gid(n);
    for (int i = 0; i < n; ++i) gid[i] = 3 * i + 7;     // not compact, not in storage order
    std::shuffle(gid.begin(), gid.end(), g);
    Particles p;
    for (int i = 0; i < n; ++i)
    {
        ParticleInit q;
        q.gid = gid[i];
        q.radius = radius[i];
        q.x = {L * u(), L * u(), 0.5 * L * u()};    // a flat box: unequal cell counts per axis
        p.add(q, 2700, 900, i >= n - nGhost);
    }
    return p;
}

PairSet listed(const NeighbourList& nl, const Particles& p)
{
    PairSet s;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::uint32_t e = nl.start[i]; e < nl.start[i + 1]; ++e)
        {
            const std::int64_t a = p.gid[i], b = p.gid[nl.j[e]];
            EXPECT_LT(a, b) << "a pair is listed on its smaller gid";
            EXPECT_TRUE(s.insert({a, b}).second) << "pair " << a << " " << b << " listed twice";
        }
    return s;
}

// Every pair within r_i + r_j + skin, ghost-ghost pairs excepted.
PairSet bruteForce(const Particles& p, double skin)
{
    PairSet s;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t k = i + 1; k < p.size(); ++k)
        {
            if (i >= p.nOwned && k >= p.nOwned) continue;
            const double cut = p.radius[i] + p.radius[k] + skin;
            if (norm2(p.x[k] - p.x[i]) < cut * cut)
                s.insert({std::min(p.gid[i], p.gid[k]), std::max(p.gid[i], p.gid[k])});
        }
    return s;
}

void expectExact(int n, int nGhost, double k, double skin, unsigned seed)
{
    const Particles p = randomBed(n, nGhost, 0.25e-3, k, seed);
    NeighbourList nl;
    nl.rebuild(p, skin, false);
    const PairSet found = listed(nl, p), all = bruteForce(p, skin);
    ASSERT_GT(all.size(), std::size_t(2 * n)) << "a bed dense enough to have pairs";
    EXPECT_EQ(found.size(), all.size());
    EXPECT_TRUE(found == all) << "the search differs from the brute-force pairs";
    // within a particle's list, partners in gid order (the force sums' order depends on it)
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::uint32_t e = nl.start[i] + 1; e < nl.start[i + 1]; ++e)
            EXPECT_LT(p.gid[nl.j[e - 1]], p.gid[nl.j[e]]);
}

} // namespace

TEST(Neighbour, PolydisperseOneToFourFindsExactlyTheBruteForcePairs)
{
    // 3000 spheres, radii 0.25 to 1 mm, skin 0.1 mm (0.4 of the smallest radius)
    expectExact(3000, 0, 4.0, 0.1e-3, 1);
}

TEST(Neighbour, PolydisperseOneToFourWithGhostsFindsExactlyTheBruteForcePairs)
{
    expectExact(3000, 400, 4.0, 0.1e-3, 2);
}

TEST(Neighbour, MonodisperseFindsExactlyTheBruteForcePairs)
{
    expectExact(2000, 0, 1.0, 0.2e-3, 3);
}

TEST(Neighbour, OneToTenWithALargeSkinFindsExactlyTheBruteForcePairs)
{
    expectExact(2000, 200, 10.0, 0.5e-3, 4);
}
