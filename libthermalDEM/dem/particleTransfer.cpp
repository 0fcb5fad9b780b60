#include "thermalDEM/dem/particleTransfer.hpp"

#include <algorithm>

namespace thermalDEM {

namespace {
// Spread the low 21 bits of v so that two zero bits separate each (Morton / Z-order code).
std::uint64_t spreadBits(std::uint64_t v)
{
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
}
}

ParticleInit initOf(const Particles& p, std::size_t i)
{
    ParticleInit q;
    q.gid = p.gid[i];
    q.x = p.x[i];
    q.v = p.v[i];
    q.omega = p.omega[i];
    q.radius = p.radius[i];
    q.T = p.T[i];
    q.material = p.material[i];
    q.kind = p.kind[i];
    return q;
}


ParticleRecord recordOf(const Particles& p, std::size_t i, const NeighbourList& nl,
                        const WallContacts& walls)
{
    ParticleRecord r;
    r.init = initOf(p, i);
    r.f = p.f[i];
    r.torque = p.torque[i];
    r.Q = p.Q[i];
    r.fExt = p.fExt[i];
    r.uFluid = p.uFluid[i];
    r.fluidImpulse = p.fluidImpulse[i];
    r.qExt = p.qExt[i];
    r.beta = p.beta[i];
    r.hS = p.hS[i];
    r.TFluid = p.TFluid[i];
    r.fluidHeat = p.fluidHeat[i];
    if (!nl.start.empty())
    {
        r.ownPairs = nl.history(i);
        for (std::size_t e = 0; e < nl.j.size(); ++e)
        {
            if (nl.j[e] != i || nl.vn0[e] == 0) continue;
            ContactState s;
            s.shear = nl.shear[e];
            s.vn0 = nl.vn0[e];
            if (!nl.roll.empty()) s.roll = nl.roll[e];
            r.heldByPartners.push_back({p.gid[nl.owner[e]], s});
        }
    }
    auto add = [&](const WallList& L, bool mesh)
    {
        if (!L.built(i)) return;
        for (std::uint32_t e = L.start[i]; e < L.start[i + 1]; ++e)
            if (L.state[e].vn0 != 0) r.walls.push_back({mesh, L.wall[e], L.tri[e], L.state[e]});
    };
    add(walls.planes(), false);
    add(walls.triangles(), true);
    return r;
}

void restoreFields(Particles& p, std::size_t i, const ParticleRecord& r)
{
    p.f[i] = r.f;
    p.torque[i] = r.torque;
    p.Q[i] = r.Q;
    p.fExt[i] = r.fExt;
    p.uFluid[i] = r.uFluid;
    p.fluidImpulse[i] = r.fluidImpulse;
    p.qExt[i] = r.qExt;
    p.beta[i] = r.beta;
    p.hS[i] = r.hS;
    p.TFluid[i] = r.TFluid;
    p.fluidHeat[i] = r.fluidHeat;
}

void restoreHistory(const Particles& p, std::size_t i, const ParticleRecord& r,
                    NeighbourList& nl, WallContacts& walls)
{
    nl.restore(i, r.ownPairs, p);
    for (const auto& h : r.heldByPartners)
    {
        const long k = indexOf(p, h.partnerGid);
        if (k < 0) continue;
        nl.restore(std::size_t(k), {{r.init.gid, h.state}}, p);
    }
    auto put = [&](WallList& L, bool mesh)
    {
        if (!L.built(i)) return;
        for (std::uint32_t e = L.start[i]; e < L.start[i + 1]; ++e)
            for (const auto& w : r.walls)
                if (w.mesh == mesh && w.wall == L.wall[e] && w.tri == L.tri[e]) L.state[e] = w.state;
    };
    put(walls.planes(), false);
    put(walls.triangles(), true);
}

long indexOf(const Particles& p, std::int64_t gid)
{
    for (std::size_t i = 0; i < p.size(); ++i) if (p.gid[i] == gid) return long(i);
    return -1;
}

std::vector<std::size_t> spatialOrder(const Particles& p)
{
    // Morton order of the cells of a grid one particle diameter wide: particles close in
    // space are close in memory in all three directions, so a contact's two particles (and
    // the next contacts') share cache lines.
    const std::size_t n = p.size();
    if (n == 0) return {};
    Vec3 lo{1e300, 1e300, 1e300};
    double rmax = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        lo = {std::min(lo.x, p.x[i].x), std::min(lo.y, p.x[i].y), std::min(lo.z, p.x[i].z)};
        rmax = std::max(rmax, p.radius[i]);
    }
    const double h = std::max(2 * rmax, 1e-300);
    std::vector<std::pair<std::uint64_t, std::size_t>> key(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        auto q = [&](double a, double l) { return std::uint64_t(std::max(0.0, (a - l) / h)); };
        const std::uint64_t m = spreadBits(q(p.x[i].x, lo.x)) | spreadBits(q(p.x[i].y, lo.y)) << 1
                              | spreadBits(q(p.x[i].z, lo.z)) << 2;
        // owned before ghosts, then Morton code, then gid for a deterministic order
        key[i] = {(std::uint64_t(i >= p.nOwned) << 63) | m, i};
    }
    std::sort(key.begin(), key.end(), [&](const auto& a, const auto& b)
    {
        return a.first != b.first ? a.first < b.first : p.gid[a.second] < p.gid[b.second];
    });
    std::vector<std::size_t> order(n);
    for (std::size_t k = 0; k < n; ++k) order[k] = key[k].second;
    return order;
}

} // namespace thermalDEM
