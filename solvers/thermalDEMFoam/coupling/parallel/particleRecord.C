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


void putGhost(packer& out, const thermalDEM::ParticleInit& p)
{
    out.put(double(p.gid));
    out.put(p.x);
    out.put(p.v);
    out.put(p.omega);
    out.put(p.radius);
    out.put(p.T);
    out.put(double(p.material));
    out.put(double(p.kind));
}


void putGhost(packer& out, const thermalDEM::Particles& P, std::size_t i)
{
    thermalDEM::ParticleInit p;
    p.gid = P.gid[i];
    p.x = P.x[i];
    p.v = P.v[i];
    p.omega = P.omega[i];
    p.radius = P.radius[i];
    p.T = P.T[i];
    p.material = P.material[i];
    p.kind = P.kind[i];
    putGhost(out, p);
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
    g.kind = int(in.get());
    return g;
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
    const thermalDEM::ParticleRecord& r,
    const particleCouplingValues::one& values
)
{
    putGhost(rec, r.init);
    rec.put(r.f); rec.put(r.torque); rec.put(r.Q);
    rec.put(r.fExt); rec.put(r.uFluid); rec.put(r.fluidImpulse);
    rec.put(r.qExt); rec.put(r.beta); rec.put(r.hS); rec.put(r.TFluid);
    rec.put(r.fluidHeat);
    rec.put(values.eps); rec.put(values.h); rec.put(values.Re); rec.put(values.G);
    putPairs(rec, r.ownPairs);
    putPairs(rec, r.heldByPartners);
    rec.put(double(r.walls.size()));
    for (const auto& w : r.walls)
    {
        rec.put(double(w.mesh)); rec.put(double(w.wall)); rec.put(double(w.tri));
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
        w.mesh = in.get() != 0;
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
