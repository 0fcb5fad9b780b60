#include "thermalDEM/dem/wallContacts.hpp"

#include "thermalDEM/dem/contact.hpp"
#include "thermalDEM/dem/conduction.hpp"
#include "thermalDEM/dem/gidIndex.hpp"

#include <algorithm>
#include <cmath>

namespace thermalDEM {

namespace {

// List of candidates for every owned particle, carrying the history of entries kept from the
// old list by (owner gid, wall, triangle); candidates(i, add) calls add(wall, tri).
template<class Candidates>
void rebuildList(WallList& L, const Particles& p, Candidates&& candidates)
{
    const std::size_t n = p.nOwned;
    WallList old;
    std::swap(old, L);
    // the old segment of owner gid g: at the same index when the particles kept their order
    // (no transfer or sort since the last build), else found by gid
    const std::size_t nOld = old.start.empty() ? 0 : old.start.size() - 1;
    bool sameOrder = nOld == n;
    for (std::size_t i = 0; i < n && sameOrder; ++i) sameOrder = old.ownerGid[i] == p.gid[i];
    static const std::vector<std::int64_t> none;
    const GidIndex oldOf(sameOrder || old.wall.empty() ? none : old.ownerGid);
    L.start.assign(n + 1, 0);
    L.ownerGid.assign(p.gid.begin(), p.gid.begin() + n);
    L.wall.reserve(old.wall.size() + n / 8);
    L.tri.reserve(old.wall.size() + n / 8);
    L.state.reserve(old.wall.size() + n / 8);
    for (std::size_t i = 0; i < n; ++i)
    {
        std::uint32_t os = 0, oe = 0;
        const long o = sameOrder ? long(i) : oldOf.find(p.gid[i]);
        if (o >= 0 && std::size_t(o) < nOld) { os = old.start[o]; oe = old.start[o + 1]; }
        candidates(i, [&](std::uint32_t w, std::uint32_t t)
        {
            L.wall.push_back(w);
            L.tri.push_back(t);
            ContactState st;
            for (std::uint32_t q = os; q < oe; ++q)
                if (old.wall[q] == w && old.tri[q] == t) { st = old.state[q]; break; }
            L.state.push_back(st);
        });
        L.start[i + 1] = std::uint32_t(L.wall.size());
    }
}

// One particle-wall contact of particle i: normal n (wall -> particle), overlap delta.
void wallContact(Particles& p, std::size_t i, const Vec3& n, double delta, const PairKernel& K,
                 ContactState& s, const KernelOptions& opt, const WallThermal& th,
                 const ContactPass& pass, EnergyLedger& ledger)
{
    const double ri = p.radius[i], mi = p.mass[i];
    ContactGeometry g;
    g.n = n;
    g.delta = delta;
    g.Rstar = ri;
    g.mstar = mi;
    g.vc = p.v[i] - cross(ri * p.omega[i], n);
    g.omegaRel = p.omega[i];
    g.Iroll = 1.4 * mi * ri * ri;
    const ContactResult c = hertzMindlin(g, K.k, s.shear, s.roll, s.vn0, opt);
    p.f[i] += c.force;
    p.torque[i] += c.mroll - ri * cross(n, c.ft);
    const double dt = pass.dt;
    if (pass.conduction && !th.adiabatic)
    {
        const double H = contactConductance(K.lambda, c.a);
        const double q = H * (th.T - p.T[i]);
        p.Q[i] += q;
        if (pass.sumH) (*pass.sumH)[i] += H;
        if (pass.advance()) ledger.wallHeat += q * dt;
    }
    if (pass.advance())
    {
        ledger.dissipated += (c.dampPower + c.slipPower) * dt;
        double heat = 0;
        if (pass.impactHeating) { heat += c.dampPower; ledger.impactHeat += c.dampPower * dt; }
        if (pass.frictionalHeating) { heat += c.slipPower; ledger.frictionHeat += c.slipPower * dt; }
        p.Q[i] += 0.5 * heat;                 // the wall keeps the other half
        ledger.wallHeat -= 0.5 * heat * dt;   // ... counted as heat the particles gave the wall
    }
}

KernelOptions kernelOptions(const ContactPass& pass)
{
    return {pass.dt, pass.advance(), pass.rolling, pass.heating()};
}

} // namespace

void WallContacts::rebuild(const Particles& p, const std::vector<PlaneWall>& planes,
                           const std::vector<TriangleWall>& meshes, double skin)
{
    rebuildList(planeList_, p, [&](std::size_t i, auto&& add)
    {
        for (std::size_t w = 0; w < planes.size(); ++w)
            if (signedDistance(planes[w], p.x[i]) < p.radius[i] + skin) add(std::uint32_t(w), 0);
    });
    // each plane entry's owner, for planeForces' pass over all entries (triangles go by owner)
    WallList& P = planeList_;
    P.owner.resize(P.wall.size());
    for (std::size_t i = 0; i + 1 < P.start.size(); ++i)
        for (std::uint32_t e = P.start[i]; e < P.start[i + 1]; ++e) P.owner[e] = std::uint32_t(i);
    if (meshes.empty())
    {
        triList_ = WallList();
        return;
    }
    // Brute force over triangles with a bounding-box reject: fine for walls of up to some
    // thousands of triangles, rebuilt with the neighbour list.
    std::vector<Vec3> bmin, bmax;
    std::vector<std::uint32_t> bm, bt;
    for (std::size_t m = 0; m < meshes.size(); ++m)
    {
        const auto& W = meshes[m];
        for (std::size_t t = 0; t < W.triangles.size(); ++t)
        {
            const Vec3& a = W.vertices[W.triangles[t][0]];
            const Vec3& b = W.vertices[W.triangles[t][1]];
            const Vec3& c = W.vertices[W.triangles[t][2]];
            bmin.push_back({std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}), std::min({a.z, b.z, c.z})});
            bmax.push_back({std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y}), std::max({a.z, b.z, c.z})});
            bm.push_back(std::uint32_t(m));
            bt.push_back(std::uint32_t(t));
        }
    }
    rebuildList(triList_, p, [&](std::size_t i, auto&& add)
    {
        const double cut = p.radius[i] + skin;
        const Vec3& x = p.x[i];
        for (std::size_t q = 0; q < bm.size(); ++q)
        {
            if (x.x < bmin[q].x - cut || x.x > bmax[q].x + cut || x.y < bmin[q].y - cut
                || x.y > bmax[q].y + cut || x.z < bmin[q].z - cut || x.z > bmax[q].z + cut)
                continue;
            const auto& W = meshes[bm[q]];
            const auto& T = W.triangles[bt[q]];
            const Vec3 cp = closestPointOnTriangle(x, W.vertices[T[0]], W.vertices[T[1]],
                                                   W.vertices[T[2]]);
            if (norm2(x - cp) < cut * cut) add(bm[q], bt[q]);
        }
    });
}

void WallContacts::compute(Particles& p, const std::vector<PlaneWall>& planes,
                           const std::vector<TriangleWall>& meshes, const PairTable& table,
                           const ContactPass& pass, ReleaseCheck& release, EnergyLedger& ledger)
{
    planeForces(p, planes, table, pass, release, ledger);
    triangleForces(p, meshes, table, pass, release, ledger);
}

void WallContacts::planeForces(Particles& p, const std::vector<PlaneWall>& planes,
                               const PairTable& table, const ContactPass& pass,
                               ReleaseCheck& release, EnergyLedger& ledger)
{
    const std::size_t n = planeList_.start.empty() ? 0 : p.nOwned;
    if (n == 0) return;
    const KernelOptions opt = kernelOptions(pass);
    // (a) every entry's distance and whether it acts (touching now, or touching before:
    // released), over all entries at once; most entries are a skin away from their plane
    const std::size_t m = planeList_.start[n];
    planeDist_.resize(m);
    planeAct_.resize(m);
    planeActive_.resize(m);
    double* __restrict dist = planeDist_.data();
    std::uint8_t* __restrict act = planeAct_.data();
    const std::uint32_t* __restrict own = planeList_.owner.data();
    const std::uint32_t* __restrict wl = planeList_.wall.data();
    const ContactState* st = planeList_.state.data();      // written in (c), not here
    const double* __restrict x = &p.x.data()->x;
    const double* __restrict rad = p.radius.data();
    const PlaneWall* W = planes.data();
#pragma omp simd
    for (std::size_t e = 0; e < m; ++e)
    {
        const std::size_t i = own[e];
        const PlaneWall& w = W[wl[e]];
        const Vec3 xi{x[3 * i], x[3 * i + 1], x[3 * i + 2]};
        const double d = signedDistance(w, xi);
        dist[e] = d;
        act[e] = !(d >= rad[i]) | (st[e].vn0 != 0);    // a NaN distance acts, as before
    }
    // (b) those entries, in order (each particle's contacts in the order of its list)
    std::uint32_t* __restrict active = planeActive_.data();
    std::size_t na = 0;
    for (std::size_t e = 0; e < m; ++e)
    {
        active[na] = std::uint32_t(e);
        na += act[e];
    }
    // (c) the contact law, or the check of a contact that ended
    for (std::size_t a = 0; a < na; ++a)
    {
        const std::uint32_t e = active[a];
        const std::size_t i = own[e];
        const double ri = p.radius[i];
        const PlaneWall& Wp = planes[wl[e]];
        ContactState& s = planeList_.state[e];
        if (dist[e] >= ri)
        {
            const double er = table.plane(wl[e], p.material[i]).e;
            release.release(s.vn0, dot(p.v[i], Wp.normal), er, Wp.name.c_str(), i, -1, p);
            s = ContactState();
            continue;
        }
        const PairKernel& K = table.plane(wl[e], p.material[i]);
        wallContact(p, i, Wp.normal, ri - dist[e], K, s, opt, Wp.thermal, pass, ledger);
    }
}

void WallContacts::triangleForces(Particles& p, const std::vector<TriangleWall>& meshes,
                                  const PairTable& table, const ContactPass& pass,
                                  ReleaseCheck& release, EnergyLedger& ledger)
{
    if (triList_.start.empty()) return;
    const std::size_t n = p.nOwned;
    const KernelOptions opt = kernelOptions(pass);
    struct Touch { double dist; Vec3 cp; std::uint32_t e; };
    std::vector<Touch> touch;
    std::vector<std::pair<Vec3, Vec3>> accepted;    // (contact point, normal)
    for (std::size_t i = 0; i < n; ++i)
    {
        const double ri = p.radius[i];
        const Vec3 x = p.x[i];
        touch.clear();
        for (std::uint32_t e = triList_.start[i]; e < triList_.start[i + 1]; ++e)
        {
            const auto& W = meshes[triList_.wall[e]];
            const auto& T = W.triangles[triList_.tri[e]];
            const Vec3 cp = closestPointOnTriangle(x, W.vertices[T[0]], W.vertices[T[1]],
                                                   W.vertices[T[2]]);
            const double d2 = norm2(x - cp);
            if (d2 >= ri * ri || d2 == 0)
            {
                ContactState& s = triList_.state[e];
                if (s.vn0 != 0)
                {
                    const Vec3 nn = d2 > 0 ? (1 / std::sqrt(d2)) * (x - cp) : Vec3{};
                    release.release(s.vn0, dot(p.v[i], nn),
                                    table.mesh(triList_.wall[e], p.material[i]).e,
                                    W.name.c_str(), i, -1, p);
                    s = ContactState();
                }
                continue;
            }
            touch.push_back({std::sqrt(d2), cp, e});
        }
        if (touch.empty()) continue;
        // Nearest first; a point that is not in front of an accepted contact plane is the same
        // contact seen from a neighbouring triangle (shared edge or vertex, flat or convex) and
        // is skipped; concave corners give two contacts, as they should.
        std::sort(touch.begin(), touch.end(),
                  [](const Touch& a, const Touch& b) { return a.dist < b.dist; });
        accepted.clear();
        for (const Touch& t : touch)
        {
            const Vec3 nrm = (1 / t.dist) * (x - t.cp);
            bool shadowed = false;
            for (const auto& a : accepted) shadowed |= dot(t.cp - a.first, a.second) <= 1e-9 * ri;
            ContactState& s = triList_.state[t.e];
            if (shadowed)
            {
                s = ContactState();
                continue;
            }
            accepted.push_back({t.cp, nrm});
            const auto& W = meshes[triList_.wall[t.e]];
            wallContact(p, i, nrm, ri - t.dist, table.mesh(triList_.wall[t.e], p.material[i]), s,
                        opt, W.thermal, pass, ledger);
        }
    }
}

void WallContacts::addElasticEnergy(double& elastic, const Particles& p,
                                    const std::vector<PlaneWall>& planes,
                                    const PairTable& table) const
{
    for (std::size_t i = 0; i + 1 < planeList_.start.size(); ++i)
    {
        for (std::uint32_t e = planeList_.start[i]; e < planeList_.start[i + 1]; ++e)
        {
            const std::uint32_t w = planeList_.wall[e];
            const double delta = p.radius[i] - signedDistance(planes[w], p.x[i]);
            elastic += contactElasticEnergy(table.plane(w, p.material[i]).k, p.radius[i], delta,
                                            planeList_.state[e].shear);
        }
    }
}

} // namespace thermalDEM
