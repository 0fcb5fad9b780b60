#include "particleInjection.H"
#include "vectorConversion.H"
#include "parallel/ranks.H"

#include "OSspecific.H"

#include <array>
#include <cmath>
#include <iomanip>
#include <map>

namespace
{

using namespace Foam;

// Spheres on a grid of cells one largest diameter wide: two spheres overlap only within
// neighbouring cells
class sphereGrid
{
    scalar cell_;
    std::map<std::array<long, 3>, std::vector<std::size_t>> grid_;

    std::array<long, 3> key(const point& p) const
    {
        return {long(std::floor(p.x()/cell_)), long(std::floor(p.y()/cell_)),
                long(std::floor(p.z()/cell_))};
    }

public:

    explicit sphereGrid(scalar dMax) : cell_(dMax) {}

    void add(const point& p, std::size_t i) { grid_[key(p)].push_back(i); }

    //- Call f(i) for every sphere i in the cells next to p's
    template<class F>
    void near(const point& p, F&& f) const
    {
        const auto k = key(p);
        for (long a = -1; a <= 1; ++a)
        for (long b = -1; b <= 1; ++b)
        for (long c = -1; c <= 1; ++c)
        {
            const auto it = grid_.find({k[0] + a, k[1] + b, k[2] + c});
            if (it == grid_.end()) continue;
            for (const std::size_t i : it->second) f(i);
        }
    }
};

} // namespace


Foam::particleInjection::particleInjection
(
    const fvMesh& mesh,
    const dictionary& props,
    const List<particleKind>& kinds,
    thermalDEM::System& sys,
    const particleLocator& locator,
    const dictionary& state
)
:
    mesh_(mesh),
    sys_(sys),
    kinds_(kinds),
    locator_(locator),
    dMax_(largestDiameter(kinds))
{
    const dictionary* inj = props.findDict("injection");
    if (!inj) return;
    const dictionary* sourceStates = state.findDict("sources");
    auto walls = [this](const point& x, scalar r) { return clearOfWalls(x, r); };
    for (const entry& e : *inj)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(*inj)
                << "injection entry " << e.keyword() << " is not a dictionary; expected"
                << " <name> { type positions | patch; kind <kind>; ... }" << nl
                << exit(FatalIOError);
        }
        const dictionary* s = sourceStates ? sourceStates->findDict(e.keyword()) : nullptr;
        sources_.emplace_back
        (
            e.keyword(), label(sources_.size()), e.dict(), props, kinds, mesh, locator,
            s ? *s : dictionary(), walls
        );
        Info<< "thermalDEM: " << sources_.back().describe().c_str() << nl;
    }
    if (sources_.empty()) return;

    // the candidates deferred when the cloud was written
    const labelList src(state.getOrDefault<labelList>("deferredSource", labelList()));
    const pointField x(state.getOrDefault<pointField>("deferredX", pointField()));
    const scalarField d(state.getOrDefault<scalarField>("deferredD", scalarField()));
    const labelList tries(state.getOrDefault<labelList>("deferredTries", labelList()));
    forAll(src, k)
    {
        deferred_.push_back({src[k], x[k], d[k], tries[k]});
    }
    nextId_ = state.getOrDefault<label>("nextId", 0);
    droppedBefore_ = state.getOrDefault<label>("dropped", 0);
    Info<< "thermalDEM: a deferred candidate is tried at " << maxTries << " CFD steps, then"
        << " dropped; a centre overlapping a DEM wall is drawn again up to "
        << injectionSource::maxWallDraws << " times" << nl;
    if (!deferred_.empty())
    {
        Info<< "thermalDEM: restart: " << label(deferred_.size())
            << " injection candidates deferred" << nl;
    }
}


bool Foam::particleInjection::clearOfWalls(const point& x, scalar r) const
{
    const thermalDEM::Vec3 p = toVec3(x);
    for (const thermalDEM::PlaneWall& w : sys_.planes())
    {
        if (thermalDEM::signedDistance(w, p) < r) return false;
    }
    for (const thermalDEM::TriangleWall& w : sys_.meshes())
    {
        for (const auto& t : w.triangles)
        {
            const thermalDEM::Vec3 c = thermalDEM::closestPointOnTriangle
            (
                p, w.vertices[t[0]], w.vertices[t[1]], w.vertices[t[2]]
            );
            if (thermalDEM::norm2(c - p) < r*r) return false;
        }
    }
    return true;
}


Foam::scalar Foam::particleInjection::impactSpeed(label k, const vector& g) const
{
    scalar u = -1;
    for (const injectionSource& src : sources_)
    {
        if (src.kind() == k) u = max(u, mag(src.U()));
    }
    if (u < 0) return 0;
    const scalar gMag = mag(g);
    scalar H = 0;
    if (gMag > 0)
    {
        const boundBox& bb = mesh_.bounds();
        const vector gh = g/gMag;
        scalar lo = GREAT, hi = -GREAT;
        const pointField corners(bb.points());
        for (const point& c : corners)
        {
            lo = min(lo, c & gh);
            hi = max(hi, c & gh);
        }
        H = hi - lo;
    }
    return u + Foam::sqrt(2*gMag*H);
}


void Foam::particleInjection::setUp()
{
    if (!any()) return;
    const auto& P = sys_.view();
    label next = 0;
    for (std::size_t i = 0; i < P.nOwned; ++i) next = max(next, label(P.gid[i]) + 1);
    nextId_ = max(nextId_, returnReduce(next, maxOp<label>()));
    Info<< "thermalDEM: injected particles are numbered from id " << nextId_ << nl;
}


Foam::particleInjection::broughtIn Foam::particleInjection::run
(
    particleCouplingValues& values,
    scalar t1,
    scalar dt
)
{
    broughtIn step;
    if (!any()) return step;

    // the step's candidates, the same on every rank: the deferred ones, then the new ones
    std::vector<injectionCandidate> cand;
    cand.swap(deferred_);
    label wallDropped0 = 0, wallDropped1 = 0;
    forAll(sources_, s)
    {
        wallDropped0 += sources_[s].wallDropped();
        sources_[s].candidates
        (
            s, t1, dt, [this](const point& x, scalar r) { return clearOfWalls(x, r); }, cand
        );
        wallDropped1 += sources_[s].wallDropped();
    }
    step.dropped = wallDropped1 - wallDropped0;
    if (cand.empty())
    {
        total_.dropped += step.dropped;
        return step;
    }

    // which rank holds each centre, and whether the particles there overlap it: the answer
    // of the lowest rank holding it (code 2 rank + overlapped; 2 nProcs: no rank)
    sphereGrid grid(dMax_);
    boundBox box;
    for (std::size_t k = 0; k < cand.size(); ++k)
    {
        grid.add(cand[k].x, k);
        box.add(cand[k].x);
    }
    box = boundBox(box.min() - vector::uniform(dMax_), box.max() + vector::uniform(dMax_));
    std::vector<char> overlapped(cand.size(), 0);
    const auto& P = sys_.view();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const point xi = toVector(P.x[i]);
        if (!box.contains(xi)) continue;
        grid.near(xi, [&](std::size_t k)
        {
            if (magSqr(cand[k].x - xi) < sqr(P.radius[i] + 0.5*cand[k].d)) overlapped[k] = 1;
        });
    }
    const label me = Pstream::myProcNo(), none = 2*Pstream::nProcs();
    labelList code(label(cand.size()), none);
    List<label> cell(label(cand.size()), -1);
    forAll(code, k)
    {
        cell[k] = locator_.treeFindCell(cand[k].x);
        if (cell[k] >= 0) code[k] = 2*me + overlapped[k];
    }
    ranks::minOverRanks(code);

    // in order: enter, defer or drop; the spheres entered this step block the later ones
    sphereGrid entered(dMax_);
    std::vector<injectionCandidate> in;
    std::vector<thermalDEM::ParticleRecord> records;
    std::vector<long> cells;
    const label firstId = nextId_;
    label droppedOverlap = 0, droppedOutside = 0;
    for (std::size_t k = 0; k < cand.size(); ++k)
    {
        injectionCandidate& c = cand[k];
        if (code[k] == none) { ++droppedOutside; continue; }
        bool free = code[k] % 2 == 0;
        entered.near(c.x, [&](std::size_t j)
        {
            if (magSqr(in[j].x - c.x) < sqr(0.5*(in[j].d + c.d))) free = false;
        });
        if (!free)
        {
            if (++c.tries >= maxTries) ++droppedOverlap;
            else deferred_.push_back(c);
            continue;
        }
        entered.add(c.x, in.size());
        in.push_back(c);
        const label id = nextId_++;
        if (code[k]/2 != me) continue;
        const injectionSource& src = sources_[c.source];
        thermalDEM::ParticleRecord r;
        r.init.gid = id;
        r.init.x = toVec3(c.x);
        r.init.v = toVec3(src.U());
        r.init.radius = 0.5*c.d;
        r.init.T = src.T();
        r.init.kind = src.kind();
        r.init.material = kinds_[src.kind()].material;
        r.TFluid = src.T();
        records.push_back(r);
        cells.push_back(cell[k]);
    }

    // the owned particles that entered here, after the others (their coupling values too)
    const std::size_t nOld = sys_.view().nOwned;
    if (!records.empty())
    {
        values.cell.resize(nOld, -1);
        values.eps.resize(nOld, 1);
        values.h.resize(nOld, 0);
        values.Re.resize(nOld, 0);
        values.G.resize(nOld, 0);
        sys_.insertOwned(records);
        for (const long c : cells)
        {
            particleCouplingValues::one v;
            v.cell = c;
            values.append(v);
        }
    }
    const auto& Q = sys_.view();
    for (std::size_t i = nOld; i < Q.nOwned; ++i) step.add(Q, i);
    step.reduce();      // every candidate of in entered on one rank
    step.dropped += droppedOverlap + droppedOutside;
    step.deferred = label(deferred_.size());
    total_ += step;
    total_.dropped += step.dropped;
    total_.deferred = step.deferred;

    writeLines(in, firstId);
    if (step.n || step.dropped)
    {
        Info<< "thermalDEM: " << step.n << " particle(s) injected in the step to t = "
            << mesh_.time().timeName() << " (" << total_.n << " in all), "
            << step.deferred << " deferred";
        if (step.dropped)
        {
            Info<< "; dropped " << step.dropped << " (" << droppedOverlap << " still overlapping"
                << " after " << maxTries << " tries, " << droppedOutside << " outside the mesh, "
                << step.dropped - droppedOverlap - droppedOutside << " on a DEM wall after "
                << injectionSource::maxWallDraws << " draws)";
        }
        Info<< nl;
    }
    return step;
}


void Foam::particleInjection::writeLines
(
    const std::vector<injectionCandidate>& entered,
    label firstId
)
{
    if (!Pstream::master() || entered.empty()) return;
    if (!file_)
    {
        const fileName dir =
            mesh_.time().globalPath()/"postProcessing"/"injection"
          / mesh_.time().timeName(mesh_.time().startTime().value());
        mkDir(dir);
        file_.reset(new std::ofstream(dir/"injected.dat"));
        *file_ << std::setprecision(17)
               << "# particles injected: time id kind d[m] x y z [m] T[K]\n";
    }
    std::ofstream& os = *file_;
    forAll(entered, j)
    {
        const injectionCandidate& c = entered[j];
        const injectionSource& src = sources_[c.source];
        os  << mesh_.time().value() << ' ' << firstId + j << ' ' << src.kind() << ' ' << c.d
            << ' ' << c.x.x() << ' ' << c.x.y() << ' ' << c.x.z() << ' ' << src.T() << '\n';
    }
    os.flush();
}


Foam::dictionary Foam::particleInjection::state() const
{
    dictionary s;
    if (!any()) return s;
    s.add("nextId", nextId_);
    s.add("dropped", droppedBefore_ + total_.dropped);
    dictionary src;
    for (const injectionSource& is : sources_) src.add(is.name(), is.state());
    s.add("sources", src);
    const label n = label(deferred_.size());
    labelList source(n), tries(n);
    pointField x(n);
    scalarField d(n);
    for (label k = 0; k < n; ++k)
    {
        source[k] = deferred_[k].source;
        x[k] = deferred_[k].x;
        d[k] = deferred_[k].d;
        tries[k] = deferred_[k].tries;
    }
    s.add("deferredSource", source);
    s.add("deferredX", x);
    s.add("deferredD", d);
    s.add("deferredTries", tries);
    return s;
}
