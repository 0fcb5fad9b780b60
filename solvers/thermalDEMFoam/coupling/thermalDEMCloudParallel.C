/*---------------------------------------------------------------------------*\
    thermalDEMCloud, domain decomposition: particles co-located with the mesh.

    Ownership: each rank owns the particles whose centres lie in its cells (a
    decomposed restart reads its processor's cloud; a start from a positions
    file or a fill keeps what its own mesh holds). No rank holds or exchanges
    data for all particles; what is exchanged is per processor patch.

    Ghosts: owned particles within halo_ of a neighbour rank's mesh bounding
    box and of one of this rank's processor patches are copied there (gid, x, v, omega, radius, T,
    material) once per CFD step, and their x, v, omega, T are refreshed every
    DEM sub-step after the drift (DEMSettings::afterDrift), so that the force
    pass sees them where their owner has them.

      halo_ = max(2 r_max + skin, [REV] r_REV + r_max) + 2 motion_,
      motion_ = deltaT max(2 |v|_max + |g| deltaT, impact speed)

    (the two particles of a pair may both move toward each other over a CFD
    step). The motion is checked at every exchange: a particle that moved more
    than motion_ gives a warning.

    Pairs owned-ghost: the DEM lists a pair on its smaller gid whether owned
    or ghost (ghost-ghost pairs are dropped), so a pair across a processor
    boundary is computed on both ranks from identical states and identical
    history; each rank applies it to its owned particle only (forces on ghosts
    are discarded). Every pair thus acts once on each of its two particles,
    with equal and opposite force and heat: momentum and heat are conserved
    across ranks as in serial.

    Migration: after the DEM sub-steps an owned particle whose centre left the
    rank's cells is sent with its full state (ParticleRecord: velocities, spin,
    temperature, last forces and heat rate, coupling fields, the histories of
    its contacts with particles and walls) to the neighbours whose patch box it
    is near; the one that finds it in its cells inserts it. The sender keeps it
    as a ghost until the ghost exchange that follows, so that its pairs with
    the sender's particles keep their history (the neighbour list carries
    history by gid over rebuilds).

    Fields: each rank maps its owned particles and its ghosts to its own cells
    (centre or divided), so a particle's volume, drag and heat reach every
    cell they lie in, on whichever rank. With divided, points outside the
    whole mesh give their share to the points inside it (the library's rule),
    so the weights are renormalised with each particle's count of inside
    points summed over its owner and ghosts. Values at a particle (fluid
    fraction, U, grad p, T) are summed over the same ranks; the coefficients
    and impulses deposited are copied from the owner to its ghosts. Both are
    point to point with the ghost exchange's sizes (copyToGhosts,
    sumFromGhosts): the same map and sums as serial, to round-off.
\*---------------------------------------------------------------------------*/

#include "thermalDEMCloud.H"

#include "processorPolyPatch.H"
#include "labelIOList.H"

#include <algorithm>
#include <fstream>
#include <unordered_map>

namespace
{

using thermalDEM::Vec3;

inline Foam::point toPoint(const Vec3& v) { return Foam::point(v.x, v.y, v.z); }

// Flat buffer of doubles: every quantity a record carries (gids as doubles: exact below 2^53).
struct packer
{
    Foam::DynamicList<Foam::scalar> buf;
    void put(double a) { buf.append(a); }
    void put(const Vec3& v) { put(v.x); put(v.y); put(v.z); }
    void put(const thermalDEM::ContactState& s) { put(s.shear); put(s.roll); put(s.vn0); }
};

struct unpacker
{
    const Foam::List<Foam::scalar>& buf;
    Foam::label k = 0;
    bool more() const { return k < buf.size(); }
    double get() { return buf[k++]; }
    Vec3 vec() { Vec3 v; v.x = get(); v.y = get(); v.z = get(); return v; }
    thermalDEM::ContactState state()
    {
        thermalDEM::ContactState s;
        s.shear = vec();
        s.roll = vec();
        s.vn0 = get();
        return s;
    }
};

Foam::boundBox expanded(const Foam::boundBox& bb, Foam::scalar h)
{
    return Foam::boundBox(bb.min() - Foam::vector::uniform(h), bb.max() + Foam::vector::uniform(h));
}

} // namespace


void Foam::thermalDEMCloud::setUpDomains()
{
    // Neighbours: the ranks whose mesh bounding box comes within reach of ours. Not only
    // those across a processor patch: in a 2 x 2 split the diagonal ranks share an edge and
    // no face, and a particle at the edge touches theirs. The boxes are O(ranks) data.
    List<boundBox> boxes(Pstream::nProcs());
    boxes[Pstream::myProcNo()] = boundBox(mesh_.points(), false);
    Pstream::gatherList(boxes);
    Pstream::scatterList(boxes);
    patchBoxes_.clear();
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (isA<processorPolyPatch>(pp)) patchBoxes_.append(boundBox(pp.localPoints(), false));
    }
    const auto& P0 = sys_->particles();
    scalar r0 = 0;
    for (std::size_t i = 0; i < P0.size(); ++i) r0 = max(r0, P0.radius[i]);
    rMax_ = returnReduce(r0, maxOp<scalar>());
    reach_ = max(20*rMax_, (revVoidFraction_ ? revRadius_ + rMax_ : 0) + 10*rMax_);
    rankBoxes_ = boxes;
    domains_.clear();
    addNeighbours();
    const auto& P = sys_->particles();
    nGlobal_ = returnReduce(label(P.nOwned), sumOp<label>());
    Info<< "thermalDEM: " << nGlobal_ << " particles decomposed with the mesh over "
        << Pstream::nProcs() << " ranks" << nl;
    Pout<< "thermalDEM: " << label(P.nOwned) << " particles owned, "
        << label(domains_.size()) << " neighbour ranks" << endl;
}


void Foam::thermalDEMCloud::addNeighbours()
{
    // the ranks whose box comes within reach_ of ours and are not neighbours yet
    const boundBox mine = expanded(rankBoxes_[Pstream::myProcNo()], reach_);
    forAll(rankBoxes_, proci)
    {
        if (proci == Pstream::myProcNo() || !mine.overlaps(rankBoxes_[proci])) continue;
        bool known = false;
        for (const neighbourDomain& d : domains_) known = known || d.proc == proci;
        if (known) continue;
        neighbourDomain d;
        d.proc = proci;
        d.box = rankBoxes_[proci];
        domains_.push_back(std::move(d));
    }
}


void Foam::thermalDEMCloud::keepLocal
(
    vectorField& x,
    vectorField& v,
    vectorField& omega,
    scalarField& d,
    scalarField& T,
    labelList& id
) const
{
    // Each rank keeps the particles whose centres its own cells hold.
    const label nAll = x.size();
    label k = 0;
    forAll(x, i)
    {
        if (treeFindCell(x[i]) < 0) continue;
        x[k] = x[i]; v[k] = v[i]; omega[k] = omega[i]; d[k] = d[i]; T[k] = T[i]; id[k] = id[i];
        ++k;
    }
    x.setSize(k); v.setSize(k); omega.setSize(k); d.setSize(k); T.setSize(k); id.setSize(k);
    const label nKept = returnReduce(k, sumOp<label>());
    if (nKept != nAll)
    {
        FatalErrorInFunction
            << nKept << " of " << nAll << " particles were found in the ranks' cells"
            << " (a particle outside the mesh, or on a processor face found by two ranks)"
            << nl << exit(FatalError);
    }
}


void Foam::thermalDEMCloud::gatherPatch(const polyPatch& pp, pointField& pts, faceList& faces)
    const
{
    // The whole wall patch on every rank (walls are surface data, not particle data): a
    // particle near a processor boundary may touch a face its neighbour holds. The faces are
    // put in the undecomposed patch's order (decomposePar's faceProcAddressing), so that
    // triangle indices, the keys of wall contact history, are those of the serial run and
    // the same on every rank; without that file, in rank order.
    labelList gFace(pp.size(), -1);
    IOobject io
    (
        "faceProcAddressing", mesh_.facesInstance(), polyMesh::meshSubDir, mesh_,
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (io.typeHeaderOk<labelIOList>(true))
    {
        const labelIOList addr(io);
        forAll(gFace, i) gFace[i] = mag(addr[pp.start() + i]) - 1;
    }
    List<pointField> allPts(Pstream::nProcs());
    List<faceList> allFaces(Pstream::nProcs());
    List<labelList> allIds(Pstream::nProcs());
    allPts[Pstream::myProcNo()] = pts;
    allFaces[Pstream::myProcNo()] = faces;
    allIds[Pstream::myProcNo()] = gFace;
    Pstream::gatherList(allPts);
    Pstream::scatterList(allPts);
    Pstream::gatherList(allFaces);
    Pstream::scatterList(allFaces);
    Pstream::gatherList(allIds);
    Pstream::scatterList(allIds);
    DynamicList<point> p;
    DynamicList<face> f;
    DynamicList<label> ids;
    bool canonical = true;
    forAll(allPts, proci)
    {
        const label offset = p.size();
        p.append(allPts[proci]);
        forAll(allFaces[proci], k)
        {
            face fc = allFaces[proci][k];
            for (label& v : fc) v += offset;
            f.append(fc);
            ids.append(allIds[proci][k]);
            canonical = canonical && allIds[proci][k] >= 0;
        }
    }
    if (canonical)
    {
        labelList order;
        sortedOrder(ids, order);
        faceList sorted(f.size());
        forAll(order, k) sorted[k] = f[order[k]];
        f = sorted;
    }
    pts.transfer(p);
    faces.transfer(f);
}


void Foam::thermalDEMCloud::updateHalo(scalar dt)
{
    const auto& P = sys_->particles();
    scalar v2 = 0;
    std::size_t iFast = 0;
    for (std::size_t i = 0; i < P.nOwned; ++i)
    {
        if (thermalDEM::norm2(P.v[i]) > v2) { v2 = thermalDEM::norm2(P.v[i]); iFast = i; }
    }
    const scalar vMax = returnReduce(std::sqrt(v2), maxOp<scalar>());
    const scalar vImpact =
        sys_->stability().impactSpeed > 0
      ? sys_->stability().impactSpeed
      : sys_->settings().maxImpactSpeed;
    motion_ = dt*max(2*vMax + mag(g_)*dt, vImpact);
    const scalar skin =
        sys_->settings().skin > 0 ? sys_->settings().skin : 0.1*rMax_;
    scalar reach = 2*rMax_ + skin;
    if (revVoidFraction_) reach = max(reach, revRadius_ + rMax_);
    halo_ = reach + 2*motion_;
    if (halo_ > reach_)
    {
        // A particle fast enough to cross the neighbourhood of the ranks in a CFD step:
        // widen it (collective: vMax is reduced), so that every rank its ghosts may reach
        // is a neighbour, and say so
        WarningInFunction
            << "particles up to " << vMax << " m/s at t = " << mesh_.time().timeName()
            << ": the ghost layer " << halo_ << " m is wider than the neighbourhood of the"
            << " ranks " << reach_ << " m, which is widened to " << 2*halo_ << " m (a smaller"
            << " deltaT keeps the ghost layer thin)" << endl;
        if (P.nOwned && std::sqrt(v2) == vMax)
        {
            Pout<< "thermalDEM: the fastest particle, " << vMax << " m/s: id " << P.gid[iFast]
                << " at " << toPoint(P.x[iFast]) << endl;
        }
        reach_ = 2*halo_;
        addNeighbours();
    }
}


void Foam::thermalDEMCloud::exchangeGhosts()
{
    const phaseClock::communicationTimer timer(clock_);
    auto& P = sys_->particles();
    updateHalo(mesh_.time().deltaTValue());

    // Owned particles near each neighbour's processor patches
    PstreamBuffers pb(Pstream::commsTypes::nonBlocking);
    for (neighbourDomain& d : domains_)
    {
        const boundBox bb = expanded(d.box, halo_);
        d.send.clear();
        packer out;
        for (std::size_t i = 0; i < P.nOwned; ++i)
        {
            // within the halo of its mesh's box and of one of our processor patches
            const point x = toPoint(P.x[i]);
            if (!bb.contains(x)) continue;
            bool near = false;
            for (const boundBox& pb : patchBoxes_) near = near || expanded(pb, halo_).contains(x);
            if (!near) continue;
            d.send.push_back(i);
            out.put(double(P.gid[i]));
            out.put(P.x[i]);
            out.put(P.v[i]);
            out.put(P.omega[i]);
            out.put(P.radius[i]);
            out.put(P.T[i]);
            out.put(double(P.material[i]));
        }
        UOPstream os(d.proc, pb);
        os << List<scalar>(std::move(out.buf));
    }
    pb.finishedSends();

    std::vector<thermalDEM::ParticleInit> in;
    for (neighbourDomain& d : domains_)
    {
        UIPstream is(d.proc, pb);
        List<scalar> buf(is);
        unpacker u{buf};
        d.ghostGid.clear();
        while (u.more())
        {
            thermalDEM::ParticleInit g;
            g.gid = std::int64_t(u.get());
            g.x = u.vec();
            g.v = u.vec();
            g.omega = u.vec();
            g.radius = u.get();
            g.T = u.get();
            g.material = int(u.get());
            d.ghostGid.push_back(g.gid);
            in.push_back(g);
        }
    }

    // Replace the ghosts all at once, then build the lists once: the pairs of ghosts that
    // stay (same gids) keep their history, carried over by gid from the last build.
    const bool initialised = !sys_->neighbours().start.empty();
    const bool stale = initialised && (listsStale_ || P.nGhost() > 0);
    if (in.empty() && stale)
    {
        // no ghost now, some before: keep one old ghost and take it out, which rebuilds (its
        // record, read from the old lists, is not used)
        P.resize(P.nOwned + 1);
        sys_->extractParticle(P.nOwned);
    }
    else
    {
        P.resize(P.nOwned);
        for (std::size_t k = 0; k + 1 < in.size(); ++k)
        {
            const auto& M = sys_->materials()[in[k].material];
            P.add(in[k], M.rho, M.cp, true);
        }
        // the last through the System: it builds the lists (once initialised)
        if (!in.empty()) sys_->addParticle(in.back(), true);
    }
    listsStale_ = false;

    // Indices of the ghosts, by gid
    std::unordered_map<std::int64_t, std::size_t> index;
    for (std::size_t i = P.nOwned; i < P.size(); ++i) index[P.gid[i]] = i;
    for (neighbourDomain& d : domains_)
    {
        d.ghost.resize(d.ghostGid.size());
        for (std::size_t k = 0; k < d.ghostGid.size(); ++k) d.ghost[k] = index.at(d.ghostGid[k]);
    }
    xExchanged_.assign(P.x.begin(), P.x.begin() + P.nOwned);
}


void Foam::thermalDEMCloud::refreshGhosts()
{
    const phaseClock::communicationTimer timer(clock_);
    // After the drift of a sub-step: the ghosts' x, v (half-step), omega and T from their
    // owners, which have just drifted the same way; the force pass then sees equal states.
    // Point to point, non-blocking, with the sizes fixed at the last ghost exchange (no size
    // exchange: this runs every DEM sub-step).
    auto& P = sys_->particles();
    const label start = UPstream::nRequests();
    const int tag = UPstream::msgType() + 7;
    refreshRecv_.resize(domains_.size());
    refreshSend_.resize(domains_.size());
    for (std::size_t k = 0; k < domains_.size(); ++k)
    {
        List<scalar>& buf = refreshRecv_[k];
        buf.setSize(10*domains_[k].ghost.size());
        if (buf.empty()) continue;
        UIPstream::read
        (
            UPstream::commsTypes::nonBlocking, domains_[k].proc,
            reinterpret_cast<char*>(buf.data()), buf.byteSize(), tag
        );
    }
    for (std::size_t k = 0; k < domains_.size(); ++k)
    {
        const neighbourDomain& d = domains_[k];
        List<scalar>& buf = refreshSend_[k];
        buf.setSize(10*d.send.size());
        if (buf.empty()) continue;
        label m = 0;
        for (std::size_t i : d.send)
        {
            buf[m++] = P.x[i].x; buf[m++] = P.x[i].y; buf[m++] = P.x[i].z;
            buf[m++] = P.v[i].x; buf[m++] = P.v[i].y; buf[m++] = P.v[i].z;
            buf[m++] = P.omega[i].x; buf[m++] = P.omega[i].y; buf[m++] = P.omega[i].z;
            buf[m++] = P.T[i];
        }
        UOPstream::write
        (
            UPstream::commsTypes::nonBlocking, d.proc,
            reinterpret_cast<const char*>(buf.cdata()), buf.byteSize(), tag
        );
    }
    UPstream::waitRequests(start);
    for (std::size_t k = 0; k < domains_.size(); ++k)
    {
        const List<scalar>& buf = refreshRecv_[k];
        label m = 0;
        for (std::size_t g : domains_[k].ghost)
        {
            P.x[g] = {buf[m], buf[m + 1], buf[m + 2]};
            P.v[g] = {buf[m + 3], buf[m + 4], buf[m + 5]};
            P.omega[g] = {buf[m + 6], buf[m + 7], buf[m + 8]};
            P.T[g] = buf[m + 9];
            m += 10;
        }
    }
}


namespace
{
// One direction of a per-particle exchange over the neighbour domains: owner to ghosts
// (each owner's values, in its send order, assigned to the ghosts, in their received order)
// or ghosts to owner (added). Width doubles per particle; non-blocking point to point with
// the sizes both sides know from the last ghost exchange.
template<class Domain>
void exchangeValues
(
    std::vector<double>& v,
    int width,
    const std::vector<Domain>& domains,
    bool toGhosts,
    int tag
)
{
    using namespace Foam;
    auto from = [&](const Domain& d) -> const std::vector<std::size_t>&
        { return toGhosts ? d.send : d.ghost; };
    auto to = [&](const Domain& d) -> const std::vector<std::size_t>&
        { return toGhosts ? d.ghost : d.send; };

    std::vector<List<scalar>> sendBuf(domains.size()), recvBuf(domains.size());
    const label start = UPstream::nRequests();
    for (std::size_t k = 0; k < domains.size(); ++k)
    {
        recvBuf[k].setSize(width*to(domains[k]).size());
        if (recvBuf[k].empty()) continue;
        UIPstream::read
        (
            UPstream::commsTypes::nonBlocking, domains[k].proc,
            reinterpret_cast<char*>(recvBuf[k].data()), recvBuf[k].byteSize(), tag
        );
    }
    for (std::size_t k = 0; k < domains.size(); ++k)
    {
        List<scalar>& buf = sendBuf[k];
        buf.setSize(width*from(domains[k]).size());
        if (buf.empty()) continue;
        label m = 0;
        for (std::size_t i : from(domains[k]))
        {
            for (int c = 0; c < width; ++c) buf[m++] = v[width*i + c];
        }
        UOPstream::write
        (
            UPstream::commsTypes::nonBlocking, domains[k].proc,
            reinterpret_cast<const char*>(buf.cdata()), buf.byteSize(), tag
        );
    }
    UPstream::waitRequests(start);
    for (std::size_t k = 0; k < domains.size(); ++k)
    {
        label m = 0;
        for (std::size_t i : to(domains[k]))
        {
            for (int c = 0; c < width; ++c, ++m)
            {
                double& x = v[width*i + c];
                x = toGhosts ? recvBuf[k][m] : x + recvBuf[k][m];
            }
        }
    }
}
} // namespace


void Foam::thermalDEMCloud::copyToGhosts(std::vector<double>& v, int width) const
{
    if (domains_.empty()) return;
    const phaseClock::communicationTimer timer(clock_);
    exchangeValues(v, width, domains_, true, UPstream::msgType() + 8);
}


void Foam::thermalDEMCloud::sumFromGhosts(std::vector<double>& v, int width) const
{
    if (domains_.empty()) return;
    const phaseClock::communicationTimer timer(clock_);
    exchangeValues(v, width, domains_, false, UPstream::msgType() + 9);
}


void Foam::thermalDEMCloud::migrate()
{
    const phaseClock::communicationTimer timer(clock_);
    auto& P = sys_->particles();
    const std::size_t n = P.nOwned;

    // Where the owned particles are now; the motion budget of the ghost layer
    cell_.resize(n, -1);
    std::vector<std::size_t> leaving;
    scalar moved2 = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const point x = toPoint(P.x[i]);
        label c = cell_[i] >= 0 ? search_->findCell(x, cell_[i]) : -1;
        if (c < 0) c = treeFindCell(x);
        cell_[i] = c;
        if (c < 0) leaving.push_back(i);
        if (i < xExchanged_.size()) moved2 = max(moved2, thermalDEM::norm2(P.x[i] - xExchanged_[i]));
    }
    const scalar moved = returnReduce(std::sqrt(moved2), maxOp<scalar>());
    if (moved > motion_ && motionWarnings_++ < 5)
    {
        WarningInFunction
            << "a particle moved " << moved << " m over the CFD step, more than the ghost"
            << " layer's motion budget " << motion_ << " m (halo " << halo_ << " m):"
            << " contacts across processor boundaries may have been missed" << endl;
    }

    // Records of the leaving particles: state and the history of their contacts
    std::unordered_map<std::int64_t, std::vector<thermalDEM::System::ContactRecord>> wallsOf;
    std::unordered_map<std::size_t, std::vector<thermalDEM::HistoryRecord>> heldOf;
    if (!leaving.empty())
    {
        for (const auto& r : sys_->contactHistory())
        {
            if (r.kind != thermalDEM::System::ContactRecord::pair) wallsOf[r.gid].push_back(r);
        }
        const auto& nl = sys_->neighbours();
        std::vector<char> isLeaving(P.size(), 0);
        for (std::size_t i : leaving) isLeaving[i] = 1;
        for (std::size_t e = 0; e < nl.j.size(); ++e)
        {
            if (!isLeaving[nl.j[e]] || nl.vn0[e] == 0) continue;
            thermalDEM::ContactState s;
            s.shear = nl.shear[e];
            s.vn0 = nl.vn0[e];
            if (!nl.roll.empty()) s.roll = nl.roll[e];
            heldOf[nl.j[e]].push_back({P.gid[nl.owner[e]], s});
        }
    }
    PstreamBuffers pb(Pstream::commsTypes::nonBlocking);
    std::vector<packer> out(domains_.size());
    label nUnsent = 0;
    for (std::size_t i : leaving)
    {
        packer rec;
        rec.put(double(P.gid[i]));
        rec.put(P.x[i]); rec.put(P.v[i]); rec.put(P.omega[i]);
        rec.put(P.radius[i]); rec.put(P.T[i]); rec.put(double(P.material[i]));
        rec.put(P.f[i]); rec.put(P.torque[i]); rec.put(P.Q[i]);
        rec.put(P.fExt[i]); rec.put(P.uFluid[i]); rec.put(P.fluidImpulse[i]);
        rec.put(P.qExt[i]); rec.put(P.beta[i]); rec.put(P.hS[i]); rec.put(P.TFluid[i]);
        rec.put(P.fluidHeat[i]);
        rec.put(i < eps_.size() ? eps_[i] : 1);
        rec.put(i < h_.size() ? h_[i] : 0);
        rec.put(i < Re_.size() ? Re_[i] : 0);
        rec.put(i < G_.size() ? G_[i] : 0);
        const auto own = sys_->neighbours().history(i);
        rec.put(double(own.size()));
        for (const auto& h : own) { rec.put(double(h.partnerGid)); rec.put(h.state); }
        const auto& held = heldOf[i];
        rec.put(double(held.size()));
        for (const auto& h : held) { rec.put(double(h.partnerGid)); rec.put(h.state); }
        const auto& walls = wallsOf[P.gid[i]];
        rec.put(double(walls.size()));
        for (const auto& w : walls)
        {
            rec.put(double(w.kind)); rec.put(double(w.other)); rec.put(double(w.tri));
            rec.put(w.state);
        }
        // to every neighbour whose patches it is near; the one holding it keeps it
        bool sent = false;
        for (std::size_t k = 0; k < domains_.size(); ++k)
        {
            if (!expanded(domains_[k].box, 1e-6*halo_).contains(toPoint(P.x[i]))) continue;
            out[k].put(double(rec.buf.size()));
            out[k].buf.append(rec.buf);
            sent = true;
        }
        if (!sent) ++nUnsent;
    }
    for (std::size_t k = 0; k < domains_.size(); ++k)
    {
        UOPstream os(domains_[k].proc, pb);
        os << List<scalar>(std::move(out[k].buf));
    }
    pb.finishedSends();

    struct arrival { thermalDEM::ParticleRecord r; label cell; double eps, h, Re, G; };
    std::vector<arrival> arrivals;
    for (const neighbourDomain& d : domains_)
    {
        UIPstream is(d.proc, pb);
        List<scalar> buf(is);
        unpacker u{buf};
        while (u.more())
        {
            const label len = label(u.get());
            const label end = u.k + len;
            arrival a;
            auto& r = a.r;
            r.init.gid = std::int64_t(u.get());
            r.init.x = u.vec(); r.init.v = u.vec(); r.init.omega = u.vec();
            r.init.radius = u.get(); r.init.T = u.get(); r.init.material = int(u.get());
            r.f = u.vec(); r.torque = u.vec(); r.Q = u.get();
            r.fExt = u.vec(); r.uFluid = u.vec(); r.fluidImpulse = u.vec();
            r.qExt = u.get(); r.beta = u.get(); r.hS = u.get(); r.TFluid = u.get();
            r.fluidHeat = u.get();
            a.eps = u.get(); a.h = u.get(); a.Re = u.get(); a.G = u.get();
            for (label m = label(u.get()); m > 0; --m)
            {
                const std::int64_t g = std::int64_t(u.get());
                r.ownPairs.push_back({g, u.state()});
            }
            for (label m = label(u.get()); m > 0; --m)
            {
                const std::int64_t g = std::int64_t(u.get());
                r.heldByPartners.push_back({g, u.state()});
            }
            for (label m = label(u.get()); m > 0; --m)
            {
                thermalDEM::ParticleRecord::Wall w;
                w.mesh = label(u.get()) == thermalDEM::System::ContactRecord::triangle;
                w.wall = std::uint32_t(u.get());
                w.tri = std::uint32_t(u.get());
                w.state = u.state();
                r.walls.push_back(w);
            }
            if (u.k != end)
            {
                FatalErrorInFunction << "corrupt migration record" << exit(FatalError);
            }
            a.cell = treeFindCell(toPoint(r.init.x));
            if (a.cell >= 0) arrivals.push_back(std::move(a));
        }
    }

    // The leaving particles become ghosts here (until the ghost exchange that follows): their
    // pairs with the particles staying keep their history through the next list build.
    if (!leaving.empty())
    {
        std::vector<char> isLeaving(n, 0);
        for (std::size_t i : leaving) isLeaving[i] = 1;
        std::vector<std::size_t> order;
        order.reserve(P.size());
        for (std::size_t i = 0; i < n; ++i) if (!isLeaving[i]) order.push_back(i);
        const std::size_t nStay = order.size();
        for (std::size_t i : leaving) order.push_back(i);
        for (std::size_t i = n; i < P.size(); ++i) order.push_back(i);
        P.permute(order);
        P.nOwned = nStay;
        auto keep = [&](auto& a)
        {
            if (a.size() != n) { a.resize(nStay); return; }
            std::remove_reference_t<decltype(a)> b(nStay);
            for (std::size_t k = 0; k < nStay; ++k) b[k] = a[order[k]];
            a.swap(b);
        };
        keep(cell_); keep(eps_); keep(h_); keep(Re_); keep(G_);
        listsStale_ = true;
    }

    // Arrivals: their ghost copy here (if any) is replaced by the owned particle, with its
    // history; insertParticle rebuilds the lists (history carried by gid) and restores it.
    for (const arrival& a : arrivals)
    {
        for (std::size_t g = P.nOwned; g < P.size(); ++g)
        {
            if (P.gid[g] == a.r.init.gid) { P.remove(g); break; }
        }
        sys_->insertParticle(a.r, false);
        cell_.push_back(a.cell);
        eps_.push_back(a.eps); h_.push_back(a.h); Re_.push_back(a.Re); G_.push_back(a.G);
        listsStale_ = false;
    }

    const label nNow = returnReduce(label(P.nOwned), sumOp<label>());
    if (nNow != nGlobal_)
    {
        const word written = writeBeforeStop();
        FatalErrorInFunction
            << nGlobal_ - nNow << " particles left the mesh (or were found by two ranks) at t = "
            << mesh_.time().timeName() << " (" << returnReduce(nUnsent, sumOp<label>())
            << " were near no processor patch). " << written << nl << exit(FatalError);
    }
    const label nArrived = returnReduce(label(arrivals.size()), sumOp<label>());
    nMigrated_ += nArrived;
    if (nArrived)
    {
        Info<< "thermalDEM: " << nArrived << " particles changed rank (" << nMigrated_
            << " since the start)" << nl;
    }
}


void Foam::thermalDEMCloud::syncGhostHistory()
{
    // At a restart: each rank restored the histories of the pairs listed on its owned
    // particles. A pair across a processor boundary listed on the ghost (its smaller gid)
    // gets its history from the ghost's owner; the ghost is put back with it.
    auto& P = sys_->particles();
    PstreamBuffers pb(Pstream::commsTypes::nonBlocking);
    for (const neighbourDomain& d : domains_)
    {
        packer out;
        for (std::size_t i : d.send)
        {
            const auto h = sys_->neighbours().history(i);
            if (h.empty()) continue;
            out.put(double(P.gid[i]));
            out.put(double(h.size()));
            for (const auto& r : h) { out.put(double(r.partnerGid)); out.put(r.state); }
        }
        UOPstream os(d.proc, pb);
        os << List<scalar>(std::move(out.buf));
    }
    pb.finishedSends();
    label nRestored = 0;
    for (const neighbourDomain& d : domains_)
    {
        UIPstream is(d.proc, pb);
        List<scalar> buf(is);
        unpacker u{buf};
        while (u.more())
        {
            const std::int64_t gid = std::int64_t(u.get());
            thermalDEM::ParticleRecord r;
            for (label m = label(u.get()); m > 0; --m)
            {
                const std::int64_t g = std::int64_t(u.get());
                r.ownPairs.push_back({g, u.state()});
            }
            std::size_t g = P.nOwned;
            while (g < P.size() && P.gid[g] != gid) ++g;
            if (g == P.size()) continue;
            r.init.gid = gid;
            r.init.x = P.x[g]; r.init.v = P.v[g]; r.init.omega = P.omega[g];
            r.init.radius = P.radius[g]; r.init.T = P.T[g]; r.init.material = P.material[g];
            P.remove(g);
            sys_->insertParticle(r, true);
            nRestored += r.ownPairs.size();
        }
    }
    std::unordered_map<std::int64_t, std::size_t> index;
    for (std::size_t i = P.nOwned; i < P.size(); ++i) index[P.gid[i]] = i;
    for (neighbourDomain& d : domains_)
    {
        for (std::size_t k = 0; k < d.ghostGid.size(); ++k) d.ghost[k] = index.at(d.ghostGid[k]);
    }
    Info<< "thermalDEM: restored " << returnReduce(nRestored, sumOp<label>())
        << " contact histories held on ghosts" << nl;
}


// ************************************************************************* //


void Foam::thermalDEMCloud::printResources(Ostream& os) const
{
    // peak resident memory of this process (VmHWM of /proc/self/status) [MB]
    scalar peakMB = 0;
    {
        std::ifstream status("/proc/self/status");
        std::string key;
        while (status >> key)
        {
            if (key == "VmHWM:") { status >> peakMB; peakMB /= 1024; break; }
        }
    }
    const label n = active_ ? label(sys_->particles().nOwned) : 0;   // no cloud: no system
    if (!Pstream::parRun())
    {
        os  << "thermalDEM: peak memory " << peakMB << " MB, " << n << " particles" << nl << endl;
        return;
    }
    const scalar c = clock_.communication(), t = clock_.total();
    const scalar share = t > 0 ? c/t : 0;
    os  << "thermalDEM: communication (ghost exchange and refresh, migration, cell-map sums;"
        << " waiting for the other ranks included): " << returnReduce(c, maxOp<scalar>())
        << " s on the slowest rank, share of the phases' time "
        << returnReduce(share, minOp<scalar>())*100 << " % to "
        << returnReduce(share, maxOp<scalar>())*100 << " % over the ranks" << nl
        << "thermalDEM: peak memory per rank " << returnReduce(peakMB, minOp<scalar>())
        << " to " << returnReduce(peakMB, maxOp<scalar>()) << " MB, particles per rank "
        << returnReduce(n, minOp<label>()) << " to " << returnReduce(n, maxOp<label>())
        << nl << endl;
}
