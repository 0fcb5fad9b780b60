#include "halo.H"
#include "ghostValues.H"
#include "particleRecord.H"
#include "vectorConversion.H"

#include "processorPolyPatch.H"
#include "PstreamBuffers.H"

#include <chrono>
#include <unordered_map>

using namespace Foam::particleRecord;

Foam::halo::halo
(
    const fvMesh& mesh,
    thermalDEM::System& sys,
    const vector& g,
    scalar revRadius,
    phaseClock& clock
)
:
    mesh_(mesh),
    sys_(sys),
    g_(g),
    revRadius_(revRadius),
    clock_(clock),
    decomposed_(Pstream::parRun())
{}


void Foam::halo::setUp(scalar rMax)
{
    if (!decomposed_) return;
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
    const auto& P = sys_.view();
    scalar r0 = rMax;
    for (std::size_t i = 0; i < P.size(); ++i) r0 = max(r0, P.radius[i]);
    rMax_ = returnReduce(r0, maxOp<scalar>());
    reach_ = max(20*rMax_, (revRadius_ > 0 ? revRadius_ + rMax_ : 0) + 10*rMax_);
    rankBoxes_ = boxes;
    domains_.clear();
    addNeighbours();
    const label nGlobal = returnReduce(label(P.nOwned), sumOp<label>());
    Info<< "thermalDEM: " << nGlobal << " particles decomposed with the mesh over "
        << Pstream::nProcs() << " ranks" << nl;
    Pout<< "thermalDEM: " << label(P.nOwned) << " particles owned, "
        << label(domains_.size()) << " neighbour ranks" << endl;
}


void Foam::halo::addNeighbours()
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


void Foam::halo::updateWidth(scalar dt)
{
    const auto& P = sys_.view();
    scalar v2 = 0;
    std::size_t iFast = 0;
    for (std::size_t i = 0; i < P.nOwned; ++i)
    {
        if (thermalDEM::norm2(P.v[i]) > v2) { v2 = thermalDEM::norm2(P.v[i]); iFast = i; }
    }
    const scalar vMax = returnReduce(std::sqrt(v2), maxOp<scalar>());
    const scalar vImpact =
        sys_.stability().impactSpeed > 0
      ? sys_.stability().impactSpeed
      : sys_.settings().maxImpactSpeed;
    motion_ = dt*max(2*vMax + mag(g_)*dt, vImpact);
    const scalar skin = sys_.settings().skin > 0 ? sys_.settings().skin : thermalDEM::defaultSkin(rMax_);
    scalar reach = 2*rMax_ + skin;
    if (revRadius_ > 0) reach = max(reach, revRadius_ + rMax_);
    width_ = reach + 2*motion_;
    if (width_ > reach_)
    {
        // A particle fast enough to cross the neighbourhood of the ranks in a CFD step:
        // widen it (collective: vMax is reduced), so that every rank its ghosts may reach
        // is a neighbour, and say so
        WarningInFunction
            << "particles up to " << vMax << " m/s at t = " << mesh_.time().timeName()
            << ": the ghost layer " << width_ << " m is wider than the neighbourhood of the"
            << " ranks " << reach_ << " m, which is widened to " << 2*width_ << " m (a smaller"
            << " deltaT keeps the ghost layer thin)" << endl;
        if (P.nOwned && std::sqrt(v2) == vMax)
        {
            Pout<< "thermalDEM: the fastest particle, " << vMax << " m/s: id " << P.gid[iFast]
                << " at " << toVector(P.x[iFast]) << endl;
        }
        reach_ = 2*width_;
        addNeighbours();
    }
}


void Foam::halo::exchange()
{
    if (!decomposed_) return;
    const phaseClock::communicationTimer timer(clock_);
    const auto& P = sys_.view();
    updateWidth(mesh_.time().deltaTValue());

    // Owned particles near each neighbour's processor patches
    PstreamBuffers pb(Pstream::commsTypes::nonBlocking);
    for (neighbourDomain& d : domains_)
    {
        const boundBox bb = expanded(d.box, width_);
        d.send.clear();
        packer out;
        for (std::size_t i = 0; i < P.nOwned; ++i)
        {
            // within the halo of its mesh's box and of one of our processor patches
            const point x = toVector(P.x[i]);
            if (!bb.contains(x)) continue;
            bool near = false;
            for (const boundBox& pb : patchBoxes_) near = near || expanded(pb, width_).contains(x);
            if (!near) continue;
            d.send.push_back(i);
            putGhost(out, P, i);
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
            in.push_back(getGhost(u));
            d.ghostGid.push_back(in.back().gid);
        }
    }

    // Replace the ghosts all at once, the lists built once: the pairs of ghosts that stay
    // (same gids) keep their history, carried over by gid from the last build.
    sys_.replaceGhosts(in);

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


bool Foam::halo::refresh(bool rebuildHere)
{
    if (domains_.empty()) return false;
    const phaseClock::communicationTimer timer(clock_);
    const auto t0 = std::chrono::steady_clock::now();
    // After the drift of a sub-step: the ghosts' x, v (half-step), omega and T from their
    // owners, which have just drifted the same way; the force pass then sees equal states.
    // Point to point, non-blocking, with the sizes fixed at the last ghost exchange (no size
    // exchange: this runs every DEM sub-step). The states travel as the System's GhostState
    // (10 doubles each), received where refreshGhosts() reads them. One more state ends each
    // message: its T is 1 when the sender's own particles moved far enough for a list
    // rebuild at this sub-step (a neighbour's rebuild is not passed on to a third rank).
    using GhostState = thermalDEM::System::GhostState;
    static_assert(sizeof(GhostState) == motionWidth*sizeof(double), "10 doubles, no padding");
    const auto& P = sys_.view();
    const label start = UPstream::nRequests();
    const int tag = UPstream::msgType() + 7;
    refreshRecv_.resize(domains_.size());
    refreshSend_.resize(domains_.size());
    for (std::size_t k = 0; k < domains_.size(); ++k)
    {
        std::vector<GhostState>& buf = refreshRecv_[k];
        const std::size_t n = domains_[k].ghost.size();
        buf.resize(n ? n + 1 : 0);
        if (buf.empty()) continue;
        UIPstream::read
        (
            UPstream::commsTypes::nonBlocking, domains_[k].proc,
            reinterpret_cast<char*>(buf.data()), buf.size()*sizeof(GhostState), tag
        );
    }
    for (std::size_t k = 0; k < domains_.size(); ++k)
    {
        const neighbourDomain& d = domains_[k];
        std::vector<GhostState>& buf = refreshSend_[k];
        const std::size_t n = d.send.size();
        buf.resize(n ? n + 1 : 0);
        if (buf.empty()) continue;
        for (std::size_t m = 0; m < n; ++m)
        {
            const std::size_t i = d.send[m];
            buf[m] = {P.x[i], P.v[i], P.omega[i], P.T[i]};
        }
        buf[n] = GhostState{};
        buf[n].T = rebuildHere ? 1 : 0;
        UOPstream::write
        (
            UPstream::commsTypes::nonBlocking, d.proc,
            reinterpret_cast<const char*>(buf.data()), buf.size()*sizeof(GhostState), tag
        );
    }
    const auto tWait = std::chrono::steady_clock::now();
    UPstream::waitRequests(start);
    const auto tReceived = std::chrono::steady_clock::now();
    bool rebuildThere = false;
    for (std::size_t k = 0; k < domains_.size(); ++k)
    {
        std::vector<GhostState>& buf = refreshRecv_[k];
        if (buf.empty()) continue;
        rebuildThere = rebuildThere || buf.back().T != 0;
        buf.pop_back();                 // (the capacity stays for the next sub-step)
        sys_.refreshGhosts(domains_[k].ghost, buf);
    }
    using seconds = std::chrono::duration<double>;
    clock_.addRefresh
    (
        seconds(std::chrono::steady_clock::now() - t0).count(),
        seconds(tReceived - tWait).count()
    );
    return rebuildThere;
}


void Foam::halo::copyToGhosts(std::vector<double>& v, int width) const
{
    if (domains_.empty()) return;
    const phaseClock::communicationTimer timer(clock_);
    exchangeGhostValues(domains_, v, width, true, UPstream::msgType() + 8);
}


void Foam::halo::sumFromGhosts(std::vector<double>& v, int width) const
{
    if (domains_.empty()) return;
    const phaseClock::communicationTimer timer(clock_);
    exchangeGhostValues(domains_, v, width, false, UPstream::msgType() + 9);
}


void Foam::halo::syncRestartHistory()
{
    if (!decomposed_) return;
    // Each rank restored the histories of the pairs listed on its owned particles. A pair
    // across a processor boundary listed on the ghost (its smaller gid) gets its history
    // from the ghost's owner; the ghost is put back with it.
    const auto& P = sys_.view();
    PstreamBuffers pb(Pstream::commsTypes::nonBlocking);
    for (const neighbourDomain& d : domains_)
    {
        packer out;
        for (std::size_t i : d.send)
        {
            const auto h = sys_.pairHistory(i);
            if (h.empty()) continue;
            out.put(double(P.gid[i]));
            putPairs(out, h);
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
            std::vector<thermalDEM::HistoryRecord> pairs;
            getPairs(u, pairs);
            if (sys_.restoreGhostHistory(gid, pairs)) nRestored += pairs.size();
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
