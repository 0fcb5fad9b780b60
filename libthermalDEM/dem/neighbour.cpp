#include "thermalDEM/dem/neighbour.hpp"

#include "thermalDEM/dem/gidIndex.hpp"
#include "thermalDEM/dem/particles.hpp"

#include <algorithm>
#include <cmath>

namespace thermalDEM {

bool NeighbourList::needsRebuild(const Particles& p, std::size_t from) const
{
    if (xBuild_.size() != p.size()) return true;
    const double lim = 0.25 * skin * skin;      // (skin/2)^2
    const std::size_t n = p.size();
    const Vec3* x = p.x.data();
    const Vec3* x0 = xBuild_.data();
    bool move = false;
    for (std::size_t i = from; i < n; ++i) move |= norm2(x[i] - x0[i]) > lim;
    return move;
}

const Vec3* NeighbourList::buildPositions(const Particles& p) const
{
    return xBuild_.size() == p.size() ? xBuild_.data() : nullptr;
}

void NeighbourList::rebuild(const Particles& p, double skinIn, bool withRolling)
{
    skin = skinIn;
    const std::size_t n = p.size();
    ++builds;

    std::vector<std::uint32_t> oldStart, oldJ;
    std::vector<Vec3> oldShear, oldRoll;
    std::vector<double> oldVn0;
    oldStart.swap(start);
    oldJ.swap(j);
    oldShear.swap(shear);
    oldVn0.swap(vn0);
    oldRoll.swap(roll);
    const GidIndex oldIndex(gidBuild_);

    // Grid: cells at least the largest cut-off wide.
    double rmax = 0;
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (std::size_t i = 0; i < n; ++i)
    {
        rmax = std::max(rmax, p.radius[i]);
        lo = {std::min(lo.x, p.x[i].x), std::min(lo.y, p.x[i].y), std::min(lo.z, p.x[i].z)};
        hi = {std::max(hi.x, p.x[i].x), std::max(hi.y, p.x[i].y), std::max(hi.z, p.x[i].z)};
    }
    const double cell = std::max(2 * rmax + skin, 1e-300);
    auto dim = [&](double a, double b) { return std::max(1L, long((b - a) / cell)); };
    long nx = n ? dim(lo.x, hi.x) : 1, ny = n ? dim(lo.y, hi.y) : 1, nz = n ? dim(lo.z, hi.z) : 1;
    while (double(nx) * ny * nz > 8.0 * n + 64)   // sparse clouds: coarser grid, same result
    {
        nx = (nx + 1) / 2; ny = (ny + 1) / 2; nz = (nz + 1) / 2;
    }
    // cell widths >= cell (the count was rounded down)
    const double cx = (hi.x - lo.x) / nx * (1 + 1e-12) + 1e-300;
    const double cy = (hi.y - lo.y) / ny * (1 + 1e-12) + 1e-300;
    const double cz = (hi.z - lo.z) / nz * (1 + 1e-12) + 1e-300;
    auto cellIx = [&](double a, double l, double c, long m)
    { return std::min(m - 1, std::max(0L, long((a - l) / c))); };
    cellOf_.resize(n);
    cellStart_.assign(std::size_t(nx * ny * nz) + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        const long c = (cellIx(p.x[i].z, lo.z, cz, nz) * ny + cellIx(p.x[i].y, lo.y, cy, ny)) * nx
                     + cellIx(p.x[i].x, lo.x, cx, nx);
        cellOf_[i] = std::uint32_t(c);
        ++cellStart_[c + 1];
    }
    for (std::size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
    sorted_.resize(n);
    {
        std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
        for (std::size_t i = 0; i < n; ++i) sorted_[fill[cellOf_[i]]++] = std::uint32_t(i);
    }

    // Half list: pair kept on the particle with the smaller gid; ghost-ghost pairs dropped.
    start.assign(n + 1, 0);
    const std::size_t guess = oldJ.size() + n;
    j.clear();
    j.reserve(guess);
    shear.clear();
    shear.reserve(guess);
    vn0.clear();
    vn0.reserve(guess);
    roll.clear();
    if (withRolling) roll.reserve(guess);
    for (std::size_t i = 0; i < n; ++i)
    {
        const long c = cellOf_[i];
        const long ix = c % nx, iy = (c / nx) % ny, iz = c / (nx * ny);
        const std::int64_t gi = p.gid[i];
        const bool ghostI = i >= p.nOwned;
        const std::size_t first = j.size();
        for (long z = std::max(0L, iz - 1); z <= std::min(nz - 1, iz + 1); ++z)
        {
            for (long y = std::max(0L, iy - 1); y <= std::min(ny - 1, iy + 1); ++y)
            {
                const long row = (z * ny + y) * nx;
                const long c0 = row + std::max(0L, ix - 1), c1 = row + std::min(nx - 1, ix + 1);
                for (std::uint32_t s = cellStart_[c0]; s < cellStart_[c1 + 1]; ++s)
                {
                    const std::uint32_t k = sorted_[s];
                    if (p.gid[k] <= gi) continue;
                    if (ghostI && k >= p.nOwned) continue;
                    const double cut = p.radius[i] + p.radius[k] + skin;
                    if (norm2(p.x[k] - p.x[i]) < cut * cut) j.push_back(k);
                }
            }
        }
        // Deterministic order within a particle's list: by partner gid.
        std::sort(j.begin() + first, j.end(),
                  [&p](std::uint32_t a, std::uint32_t b) { return p.gid[a] < p.gid[b]; });
        // Carry history over from the old segment of the same owner.
        std::uint32_t os = 0, oe = 0;
        const long o = oldIndex.find(gi);
        if (o >= 0 && std::size_t(o) + 1 < oldStart.size()) { os = oldStart[o]; oe = oldStart[o + 1]; }
        for (std::size_t e = first; e < j.size(); ++e)
        {
            const std::int64_t g = p.gid[j[e]];
            long hit = -1;
            for (std::uint32_t q = os; q < oe; ++q)
            {
                if (gidBuild_[oldJ[q]] == g) { hit = q; break; }
            }
            const bool had = hit >= 0 && oldVn0[hit] != 0;
            shear.push_back(had ? oldShear[hit] : Vec3{});
            vn0.push_back(had ? oldVn0[hit] : 0.0);
            if (withRolling) roll.push_back(had && !oldRoll.empty() ? oldRoll[hit] : Vec3{});
        }
        start[i + 1] = std::uint32_t(j.size());
    }
    wasTouching.resize(j.size());
    for (std::size_t e = 0; e < j.size(); ++e) wasTouching[e] = vn0[e] != 0;
    owner.resize(j.size());
    for (std::size_t i = 0; i < n; ++i)
        for (std::uint32_t e = start[i]; e < start[i + 1]; ++e) owner[e] = std::uint32_t(i);
    xBuild_.assign(p.x.begin(), p.x.end());
    gidBuild_.assign(p.gid.begin(), p.gid.end());
}

std::vector<HistoryRecord> NeighbourList::history(std::size_t i) const
{
    std::vector<HistoryRecord> h;
    for (std::uint32_t e = start[i]; e < start[i + 1]; ++e)
    {
        if (vn0[e] == 0) continue;
        ContactState s;
        s.shear = shear[e];
        s.vn0 = vn0[e];
        if (!roll.empty()) s.roll = roll[e];
        h.push_back({gidBuild_[j[e]], s});
    }
    return h;
}

void NeighbourList::restore(std::size_t i, const std::vector<HistoryRecord>& h, const Particles& p)
{
    for (std::uint32_t e = start[i]; e < start[i + 1]; ++e)
    {
        for (const auto& r : h)
        {
            if (p.gid[j[e]] != r.partnerGid) continue;
            shear[e] = r.state.shear;
            vn0[e] = r.state.vn0;
            wasTouching[e] = r.state.vn0 != 0;
            if (!roll.empty()) roll[e] = r.state.roll;
        }
    }
}

long NeighbourList::touching() const
{
    long c = 0;
    for (double v : vn0) c += v != 0;
    return c;
}

} // namespace thermalDEM
