#include "particleRecord.H"
#include "error.H"

namespace Foam
{
namespace particleRecord
{

thermalDEM::Vec3 unpacker::vec()
{
    thermalDEM::Vec3 v;
    v.x = get();
    v.y = get();
    v.z = get();
    return v;
}


thermalDEM::ContactState unpacker::state()
{
    thermalDEM::ContactState s;
    s.shear = vec();
    s.roll = vec();
    s.vn0 = get();
    return s;
}


void putGhost(packer& out, const thermalDEM::Particles& P, std::size_t i)
{
    out.put(double(P.gid[i]));
    out.put(P.x[i]);
    out.put(P.v[i]);
    out.put(P.omega[i]);
    out.put(P.radius[i]);
    out.put(P.T[i]);
    out.put(double(P.material[i]));
}


thermalDEM::ParticleInit getGhost(unpacker& in)
{
    thermalDEM::ParticleInit g;
    g.gid = std::int64_t(in.get());
    g.x = in.vec();
    g.v = in.vec();
    g.omega = in.vec();
    g.radius = in.get();
    g.T = in.get();
    g.material = int(in.get());
    return g;
}


void putMotion(double* buf, const thermalDEM::Particles& P, std::size_t i)
{
    buf[0] = P.x[i].x; buf[1] = P.x[i].y; buf[2] = P.x[i].z;
    buf[3] = P.v[i].x; buf[4] = P.v[i].y; buf[5] = P.v[i].z;
    buf[6] = P.omega[i].x; buf[7] = P.omega[i].y; buf[8] = P.omega[i].z;
    buf[9] = P.T[i];
}


void getMotion(const double* buf, thermalDEM::Particles& P, std::size_t g)
{
    P.x[g] = {buf[0], buf[1], buf[2]};
    P.v[g] = {buf[3], buf[4], buf[5]};
    P.omega[g] = {buf[6], buf[7], buf[8]};
    P.T[g] = buf[9];
}


void putPairs(packer& out, const std::vector<thermalDEM::HistoryRecord>& pairs)
{
    out.put(double(pairs.size()));
    for (const auto& h : pairs) { out.put(double(h.partnerGid)); out.put(h.state); }
}


void getPairs(unpacker& in, std::vector<thermalDEM::HistoryRecord>& pairs)
{
    for (label m = label(in.get()); m > 0; --m)
    {
        const std::int64_t g = std::int64_t(in.get());
        pairs.push_back({g, in.state()});
    }
}


void putMigrant
(
    packer& rec,
    const thermalDEM::Particles& P,
    std::size_t i,
    const particleCouplingValues::one& values,
    const std::vector<thermalDEM::HistoryRecord>& ownPairs,
    const std::vector<thermalDEM::HistoryRecord>& heldByPartners,
    const std::vector<thermalDEM::System::ContactRecord>& walls
)
{
    putGhost(rec, P, i);
    rec.put(P.f[i]); rec.put(P.torque[i]); rec.put(P.Q[i]);
    rec.put(P.fExt[i]); rec.put(P.uFluid[i]); rec.put(P.fluidImpulse[i]);
    rec.put(P.qExt[i]); rec.put(P.beta[i]); rec.put(P.hS[i]); rec.put(P.TFluid[i]);
    rec.put(P.fluidHeat[i]);
    rec.put(values.eps); rec.put(values.h); rec.put(values.Re); rec.put(values.G);
    putPairs(rec, ownPairs);
    putPairs(rec, heldByPartners);
    rec.put(double(walls.size()));
    for (const auto& w : walls)
    {
        rec.put(double(w.kind)); rec.put(double(w.other)); rec.put(double(w.tri));
        rec.put(w.state);
    }
}


void appendMigrant(packer& out, const packer& rec)
{
    out.put(double(rec.buf.size()));
    out.buf.append(rec.buf);
}


migrant getMigrant(unpacker& in)
{
    const label len = label(in.get());
    const label end = in.k + len;
    migrant a;
    auto& r = a.r;
    r.init = getGhost(in);
    r.f = in.vec(); r.torque = in.vec(); r.Q = in.get();
    r.fExt = in.vec(); r.uFluid = in.vec(); r.fluidImpulse = in.vec();
    r.qExt = in.get(); r.beta = in.get(); r.hS = in.get(); r.TFluid = in.get();
    r.fluidHeat = in.get();
    a.values.eps = in.get(); a.values.h = in.get(); a.values.Re = in.get();
    a.values.G = in.get();
    getPairs(in, r.ownPairs);
    getPairs(in, r.heldByPartners);
    for (label m = label(in.get()); m > 0; --m)
    {
        thermalDEM::ParticleRecord::Wall w;
        w.mesh = label(in.get()) == thermalDEM::System::ContactRecord::triangle;
        w.wall = std::uint32_t(in.get());
        w.tri = std::uint32_t(in.get());
        w.state = in.state();
        r.walls.push_back(w);
    }
    if (in.k != end)
    {
        FatalErrorInFunction << "corrupt migration record" << exit(FatalError);
    }
    return a;
}

} // namespace particleRecord
} // namespace Foam
