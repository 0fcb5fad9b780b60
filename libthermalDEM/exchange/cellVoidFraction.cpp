#include "thermalDEM/exchange/cellVoidFraction.hpp"

#include "thermalDEM/common/error.hpp"
#include "thermalDEM/exchange/inputChecks.hpp"

#include <algorithm>
#include <cmath>

namespace thermalDEM {
namespace exchange {

namespace {

void checkCell(long c)
{
    if (c < -1)
    {
        throw InputError("cellLocator", "cell", str(c), "a cell index >= 0, or -1 outside");
    }
}

} // namespace

std::vector<Vec3> dividedPoints(double r)
{
    requirePositive("divided", "radius", r);
    const double a = std::cbrt(1.0 / 29.0), b = std::cbrt(15.0 / 29.0);
    const double r1 = r * std::cbrt(0.5 * (a * a * a + b * b * b));
    const double r2 = r * std::cbrt(0.5 * (b * b * b + 1.0));
    std::vector<Vec3> dirs;
    for (int k = 0; k < 3; ++k)
    {
        for (double s : {-1.0, 1.0})
        {
            Vec3 e{0.0, 0.0, 0.0};
            e[k] = s;
            dirs.push_back(e);
        }
    }
    const double q = 1.0 / std::sqrt(3.0);
    for (double sx : {-q, q})
        for (double sy : {-q, q})
            for (double sz : {-q, q}) dirs.push_back({sx, sy, sz});
    std::vector<Vec3> pts{{0.0, 0.0, 0.0}};
    for (double rr : {r1, r2})
    {
        for (const Vec3& e : dirs) pts.push_back({rr * e[0], rr * e[1], rr * e[2]});
    }
    return pts;
}

ParticleCellMap centre(const SphereSet& p, const CellLocator& locate)
{
    ParticleCellMap m;
    m.offset.reserve(p.n + 1);
    m.offset.push_back(0);
    for (std::size_t i = 0; i < p.n; ++i)
    {
        const long c = locate(p.centre[i]);
        checkCell(c);
        if (c >= 0)
        {
            m.cell.push_back(c);
            m.weight.push_back(1.0);
        }
        m.inside.push_back(c >= 0 ? 1u : 0u);
        m.offset.push_back(m.cell.size());
    }
    return m;
}

ParticleCellMap divided(const SphereSet& p, const CellLocator& locate)
{
    ParticleCellMap m;
    m.offset.reserve(p.n + 1);
    m.offset.push_back(0);
    std::vector<long> hits;
    static const std::vector<Vec3> unit = dividedPoints(1.0);
    for (std::size_t i = 0; i < p.n; ++i)
    {
        requirePositive("divided", "radius of particle", i, p.radius[i]);
        const double r = p.radius[i];
        hits.clear();
        for (const Vec3& o : unit)
        {
            const Vec3 x{p.centre[i][0] + r * o[0], p.centre[i][1] + r * o[1],
                           p.centre[i][2] + r * o[2]};
            const long c = locate(x);
            checkCell(c);
            if (c >= 0) hits.push_back(c);
        }
        std::sort(hits.begin(), hits.end());
        const double w = hits.empty() ? 0.0 : 1.0 / static_cast<double>(hits.size());
        for (std::size_t k = 0; k < hits.size();)
        {
            std::size_t e = k;
            while (e < hits.size() && hits[e] == hits[k]) ++e;
            m.cell.push_back(hits[k]);
            m.weight.push_back(w * static_cast<double>(e - k));
            k = e;
        }
        m.inside.push_back(static_cast<unsigned>(hits.size()));
        m.offset.push_back(m.cell.size());
    }
    return m;
}

const Selector<CellMapping>& cellMappings()
{
    static const Selector<CellMapping> maps(
        "voidFractionModel", {{"centre", &centre}, {"divided", &divided}});
    return maps;
}

CellMapping selectCellMapping(const std::string& name)
{
    return cellMappings().select(name);
}

std::vector<double> cellSolidVolume(const ParticleCellMap& map, const SphereSet& p,
                                    std::size_t nCells)
{
    if (map.offset.size() != p.n + 1)
    {
        throw InputError("cellSolidVolume", "map", "a map of " + str(map.offset.size() - 1)
                         + " particles", "a map of the " + str(p.n) + " particles given");
    }
    std::vector<double> Vs(nCells, 0.0);
    for (std::size_t i = 0; i < p.n; ++i)
    {
        const double V = ballVolume(p.radius[i]);
        for (std::size_t k = map.offset[i]; k < map.offset[i + 1]; ++k)
        {
            const long c = map.cell[k];
            if (c < 0 || static_cast<std::size_t>(c) >= nCells)
            {
                throw InputError("cellSolidVolume", "cell", str(c),
                                 "an index below the number of cells " + str(nCells));
            }
            Vs[static_cast<std::size_t>(c)] += map.weight[k] * V;
        }
    }
    return Vs;
}

std::vector<double> cellVoidFraction(const ParticleCellMap& map, const SphereSet& p,
                                     const std::vector<double>& cellVolumes)
{
    std::vector<double> eps = cellSolidVolume(map, p, cellVolumes.size());
    for (std::size_t c = 0; c < eps.size(); ++c)
    {
        requirePositive("cellVoidFraction", "volume of cell", c, cellVolumes[c]);
        eps[c] = std::min(std::max(1.0 - eps[c] / cellVolumes[c], 0.0), 1.0);
    }
    return eps;
}

} // namespace exchange
} // namespace thermalDEM
