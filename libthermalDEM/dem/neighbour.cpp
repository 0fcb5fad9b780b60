#include "dem/neighbour.hpp"

#include "dem/particles.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace thermalDEM {

bool NeighbourList::needsRebuild(const Particles& p) const
{
    if (xBuild_.size() != p.size()) return true;
    const double lim = 0.25 * skin * skin;      // (skin/2)^2
    const std::size_t n = p.size();
    const Vec3* x = p.x.data();
    const Vec3* x0 = xBuild_.data();
    bool move = false;
    for (std::size_t i = 0; i < n; ++i) move |= norm2(x[i] - x0[i]) > lim;
    return move;
}

void NeighbourList::rebuild(const Particles& p, double skinIn)
{
    skin = skinIn;
    const std::size_t n = p.size();
    ++builds;

    // Old history by owner gid (storage order may have changed since the last build).
    std::unordered_map<std::int64_t, std::uint32_t> oldSeg;
    std::vector<std::int64_t> oldOwner;
    const bool hadHistory = !start.empty();
    if (hadHistory)
    {
        oldSeg.reserve(2 * ownerGid_.size());
        for (std::size_t k = 0; k + 1 < start.size(); ++k)
        {
            if (start[k + 1] > start[k]) oldSeg.emplace(ownerGid_[k], std::uint32_t(k));
        }
    }
    std::vector<std::uint32_t> oldStart;
    std::vector<std::int64_t> oldGid;
    std::vector<ContactState> oldState;
    oldStart.swap(start);
    oldGid.swap(partnerGid);
    oldState.swap(state);
    j.clear();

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
    auto dim = [&](double a, double b) { return std::max(1L, long((b - a) / cell) + 1); };
    long nx = n ? dim(lo.x, hi.x) : 1, ny = n ? dim(lo.y, hi.y) : 1, nz = n ? dim(lo.z, hi.z) : 1;
    while (double(nx) * ny * nz > 8.0 * n + 64)   // sparse clouds: coarser grid, same result
    {
        nx = (nx + 1) / 2; ny = (ny + 1) / 2; nz = (nz + 1) / 2;
    }
    const double cx = nx > 1 ? (hi.x - lo.x) / (nx - 1e-9) : 1e300;
    const double cy = ny > 1 ? (hi.y - lo.y) / (ny - 1e-9) : 1e300;
    const double cz = nz > 1 ? (hi.z - lo.z) / (nz - 1e-9) : 1e300;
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
    j.reserve(oldGid.size() + n);
    partnerGid.clear();
    partnerGid.reserve(oldGid.size() + n);
    state.clear();
    state.reserve(oldGid.size() + n);
    ownerGid_.assign(p.gid.begin(), p.gid.end());
    for (std::size_t i = 0; i < n; ++i)
    {
        const long c = cellOf_[i];
        const long ix = c % nx, iy = (c / nx) % ny, iz = c / (nx * ny);
        const std::int64_t gi = p.gid[i];
        const bool ghostI = i >= p.nOwned;
        const std::size_t first = j.size();
        for (long dz = -1; dz <= 1; ++dz)
        {
            const long z = iz + dz;
            if (z < 0 || z >= nz) continue;
            for (long dy = -1; dy <= 1; ++dy)
            {
                const long y = iy + dy;
                if (y < 0 || y >= ny) continue;
                for (long dx = -1; dx <= 1; ++dx)
                {
                    const long xx = ix + dx;
                    if (xx < 0 || xx >= nx) continue;
                    const long cc = (z * ny + y) * nx + xx;
                    for (std::uint32_t s = cellStart_[cc]; s < cellStart_[cc + 1]; ++s)
                    {
                        const std::uint32_t k = sorted_[s];
                        if (p.gid[k] <= gi) continue;
                        if (ghostI && k >= p.nOwned) continue;
                        const double cut = p.radius[i] + p.radius[k] + skin;
                        if (norm2(p.x[k] - p.x[i]) < cut * cut) j.push_back(k);
                    }
                }
            }
        }
        // Deterministic order within a particle's list: by partner gid.
        std::sort(j.begin() + first, j.end(),
                  [&p](std::uint32_t a, std::uint32_t b) { return p.gid[a] < p.gid[b]; });
        // Carry history over from the old segment of the same owner.
        std::uint32_t os = 0, oe = 0;
        if (hadHistory)
        {
            auto it = oldSeg.find(gi);
            if (it != oldSeg.end()) { os = oldStart[it->second]; oe = oldStart[it->second + 1]; }
        }
        for (std::size_t e = first; e < j.size(); ++e)
        {
            const std::int64_t g = p.gid[j[e]];
            partnerGid.push_back(g);
            ContactState st;
            for (std::uint32_t q = os; q < oe; ++q)
            {
                if (oldGid[q] == g) { st = oldState[q]; break; }
            }
            state.push_back(st);
        }
        start[i + 1] = std::uint32_t(j.size());
    }
    xBuild_.assign(p.x.begin(), p.x.end());
}

std::vector<std::uint32_t> NeighbourList::cellOrder(const Particles& p, double skinIn)
{
    // Build the grid only (cheap) and return particles in cell order.
    skin = skinIn;
    rebuild(p, skinIn);
    return sorted_;
}

} // namespace thermalDEM
