#include "particleSources.H"
#include "vectorConversion.H"
#include "propertiesKeywords.H"
#include "restartChecks.H"

#include "thermalDEM/dem/inputValidation.hpp"

#include "IFstream.H"
#include "mathematicalConstants.H"
#include "labelIOField.H"
#include "passiveParticleCloud.H"
#include "scalarIOField.H"
#include "vectorIOField.H"
#include "volFields.H"

#include <array>
#include <cmath>
#include <map>
#include <sstream>

namespace
{

using namespace Foam;

// The initial state of the particles, one entry each
struct particleSet
{
    vectorField x, v, omega;
    scalarField d, T;
    labelList id, kind;

    // at rest, of kind k (number kindIndex) at its temperature; d already set
    void atRest(const particleKind& k, label kindIndex)
    {
        v.setSize(x.size(), Zero);
        omega.setSize(x.size(), Zero);
        T.setSize(x.size(), k.T);
        kind.setSize(x.size(), kindIndex);
    }

    void append(const particleSet& o)
    {
        x.append(o.x); v.append(o.v); omega.append(o.omega);
        d.append(o.d); T.append(o.T); id.append(o.id); kind.append(o.kind);
    }
};


// The cloud written at the start time, with the restart state when written by this solver
// (ours: the marker is there, so the exact state must be too)
particleSet readCloud
(
    const fvMesh& mesh,
    const word& cloudName,
    const fileName& cloudDir,
    bool ours,
    const List<particleKind>& kinds,
    autoPtr<cloudIO::restartState>& restart
)
{
    particleSet s;
    passiveParticleCloud c(mesh, cloudName, false);
    s.x.setSize(c.size());
    label i = 0;
    for (const passiveParticle& pp : c) s.x[i++] = pp.position();
    if (c.size() == 0 && !isFile(cloudDir/"U"))
    {
        return s;       // no particle on this rank (the cloud above is built on every rank)
    }
    auto read = [&](const word& name)
    {
        return IOobject(name, mesh.time().timeName(), c, IOobject::MUST_READ, IOobject::NO_WRITE);
    };
    s.v = vectorIOField(read("U"));
    s.omega = vectorIOField(read("omega"));
    s.d = scalarIOField(read("d"));
    s.T = scalarIOField(read("T"));
    s.id = labelIOField(read("id"));
    if (isFile(cloudDir/"kind"))
    {
        s.kind = labelIOField(read("kind"));
    }
    else if (kinds.size() == 1)
    {
        s.kind.setSize(s.id.size(), 0);     // written before kinds: all of the one kind
    }
    else
    {
        FatalErrorInFunction
            << "restart from " << cloudDir << ": the cloud has no kind field, but particles {}"
            << " has " << kinds.size() << " kinds " << kindNames(kinds) << nl
            << "    A cloud written without kinds restarts with one kind only" << nl
            << exit(FatalError);
    }
    // exact state beyond OpenFOAM's barycentric positions, when written by us
    if (ours && s.x.size() && !isFile(cloudDir/"position"))
    {
        FatalErrorInFunction
            << "restart from " << cloudDir << ": position (the exact centres) is missing,"
            << " but this solver wrote the cloud with its restart state" << nl
            << "    Without it the restart is not exact: restore it, or restart from an"
            << " earlier time" << nl << exit(FatalError);
    }
    if (isFile(cloudDir/"position"))
    {
        s.x = vectorIOField(read("position"));
        restartChecks::requireLength(s.x, "position", c.size(), cloudDir);
        restartChecks::requireLength(s.id, "id", c.size(), cloudDir);
        restart = cloudIO::readRestartState(c, cloudDir, cloudName, s.id);
    }
    const label n = s.x.size();
    restartChecks::requireLength(s.v, "U", n, cloudDir);
    restartChecks::requireLength(s.omega, "omega", n, cloudDir);
    restartChecks::requireLength(s.d, "d", n, cloudDir);
    restartChecks::requireLength(s.T, "T", n, cloudDir);
    restartChecks::requireLength(s.id, "id", n, cloudDir);
    restartChecks::requireLength(s.kind, "kind", n, cloudDir);
    forAll(s.kind, i)
    {
        if (s.kind[i] < 0 || s.kind[i] >= kinds.size())
        {
            FatalErrorInFunction
                << "restart from " << cloudDir << ": particle " << s.id[i] << " has kind "
                << s.kind[i] << ", but particles {} has the kinds 0.." << kinds.size() - 1
                << " " << kindNames(kinds) << nl << exit(FatalError);
        }
    }
    if (restart.valid())
    {
        restartChecks::requireLength(restart->f, "f", n, cloudDir);
        restartChecks::requireLength(restart->torque, "torque", n, cloudDir);
        restartChecks::requireLength(restart->Q, "Q", n, cloudDir);
    }
    Info<< "thermalDEM: restarting " << s.x.size() << " particles from " << cloudDir << nl;
    return s;
}


// A particle larger than the whole mesh cannot be in it: d given in mm for m, most often
// (against the largest extent, so that a slab one particle thick is not refused)
void requireSmallerThanMesh(const fvMesh& mesh, const dictionary& pd, scalar d)
{
    // (d: the kind's largest diameter)
    const scalar largest = cmptMax(mesh.bounds().span());
    if (d > largest)
    {
        FatalIOErrorInFunction(pd)
            << "particles d " << d << " [m] is larger than the mesh, whose largest extent"
            << " is " << largest << " m (bounds " << mesh.bounds() << ")" << nl
            << "    d is in metres: d 0.0015 for 1.5 mm" << nl << exit(FatalIOError);
    }
}


// A positions file with no particle is refused (a run without particles has no
// thermalDEMProperties)
void noParticles(const dictionary& pd, const word& file, label n)
{
    if (n == 0)
    {
        FatalIOErrorInFunction(pd)
            << "positionsFile " << file << ": constant/" << file << " holds no particle" << nl
            << "    Give it the particles' centres; for a kind that only enters during the"
            << " run, remove positionsFile and name the kind in injection {}; to solve the"
            << " fluid alone, remove constant/thermalDEMProperties" << nl << exit(FatalIOError);
    }
}


// Which of the ids 0..nAll-1 no rank holds, and which two ranks hold (the ids kept here
// given); collective. The first few of each, for the error message.
std::string unplacedIds(label nAll, const UList<label>& kept)
{
    labelList count(nAll, 0);
    for (const label i : kept) ++count[i];
    Pstream::listCombineGather(count, plusEqOp<label>());
    Pstream::listCombineScatter(count);
    std::string none, twice;
    label nNone = 0, nTwice = 0;
    forAll(count, i)
    {
        if (count[i] == 0 && nNone++ < 5) none += " " + std::to_string(i);
        if (count[i] > 1 && nTwice++ < 5) twice += " " + std::to_string(i);
    }
    std::string out;
    if (nNone) out += " " + std::to_string(nNone) + " in no rank's cells (outside the mesh?), "
                      "first ids:" + none + ";";
    if (nTwice) out += " " + std::to_string(nTwice) + " held by two ranks (on a processor"
                       " face), first ids:" + twice + ";";
    return out;
}


// constant/<file>; in a decomposed run the undecomposed case's, streamed: each rank keeps
// the particles its cells hold as it reads, so that no rank holds all of them. The branch
// stays: on one rank every particle is kept, so that one outside the mesh is reported by
// the locate phase with its id; the decomposed read can only count the ones no rank holds.
particleSet readPositionsFile
(
    const fvMesh& mesh,
    const dictionary& pd,
    const particleLocator& locator
)
{
    particleSet s;
    const word file = pd.get<word>("positionsFile");
    if (!Pstream::parRun())
    {
        s.x = vectorIOField(IOobject(file, mesh.time().constant(), mesh, IOobject::MUST_READ));
        noParticles(pd, file, s.x.size());
        s.id = identity(s.x.size());
        return s;
    }
    const fileName f = mesh.time().globalPath()/mesh.time().constant()/file;
    IFstream is(f);
    if (!is.good())
    {
        FatalIOErrorInFunction(pd) << "cannot read positionsFile " << f << nl
            << exit(FatalIOError);
    }
    IOobject hdr(file, mesh.time().constant(), mesh);
    hdr.readHeader(is);
    const label nAll = readLabel(is);
    noParticles(pd, file, nAll);
    is.readBegin("positionsFile");
    DynamicList<point> kept;
    DynamicList<label> ids;
    for (label i = 0; i < nAll; ++i)
    {
        point p;
        is >> p;
        if (locator.treeFindCell(p) >= 0) { kept.append(p); ids.append(i); }
    }
    is.readEnd("positionsFile");
    s.x.transfer(kept);
    s.id.transfer(ids);
    const label nKept = returnReduce(s.x.size(), sumOp<label>());
    if (nKept != nAll)
    {
        const std::string which = unplacedIds(nAll, s.id);
        FatalIOErrorInFunction(pd)
            << nKept << " of the " << nAll << " particles of " << f << " were found"
            << " in the ranks' cells:" << which.c_str() << nl << exit(FatalIOError);
    }
    return s;
}


// Random sequential addition of equal spheres saturates at a solid fraction of 0.3841 in
// unbounded space (Torquato, Uche & Stillinger 2006), less in a box with walls: a fill
// above it can never be placed, and would only be found so after 1000 tries a particle
// (minutes for a million). Refused at once, against the whole box min..max. (Spheres of
// several sizes pack denser; the bound stays the one of equal spheres.)
void requireFillable(const dictionary& fd, label n, scalar solid, const std::string& sizes)
{
    const scalar saturation = 0.3841;
    const vector span = fd.get<vector>("max") - fd.get<vector>("min");
    const scalar box = cmptProduct(span);
    if (!(box > 0) || solid > saturation*box)
    {
        FatalIOErrorInFunction(fd)
            << "fill number " << n << " of " << sizes.c_str() << " in the box min "
            << fd.get<vector>("min") << " max " << fd.get<vector>("max")
            << " is a solid fraction of " << (box > 0 ? solid/box : GREAT)
            << ": random filling cannot exceed " << saturation << " (its saturation)" << nl
            << "    Use a larger box (or fewer particles) and let the particles settle" << nl
            << exit(FatalIOError);
    }
}


// The spheres placed so far by the fills of all kinds, on a grid of cells one largest
// diameter wide (two spheres overlap only within neighbouring cells)
struct placedSpheres
{
    scalar cell;
    std::map<std::array<long, 3>, std::vector<label>> grid;
    DynamicList<point> x;
    DynamicList<scalar> r;

    explicit placedSpheres(scalar dMax) : cell(dMax) {}

    std::array<long, 3> key(const point& p) const
    {
        return
        {
            long(std::floor(p.x()/cell)), long(std::floor(p.y()/cell)), long(std::floor(p.z()/cell))
        };
    }

    bool free(const point& p, scalar rp) const
    {
        const auto k = key(p);
        for (long a = -1; a <= 1; ++a)
        for (long b = -1; b <= 1; ++b)
        for (long c = -1; c <= 1; ++c)
        {
            auto it = grid.find({k[0] + a, k[1] + b, k[2] + c});
            if (it == grid.end()) continue;
            for (label j : it->second)
            {
                if (magSqr(x[j] - p) < sqr(rp + r[j])) return false;
            }
        }
        return true;
    }

    void add(const point& p, scalar rp)
    {
        grid[key(p)].push_back(x.size());
        x.append(p);
        r.append(rp);
    }
};


// Random sequential addition of one kind: uniform random centres in the box, kept when they
// overlap no sphere placed before (of any kind) and lie in the mesh. The kind's particle j
// has the diameter kind.diameter(j). Deterministic for a given seed (its own 64-bit
// generator, not the library's distributions, so every machine gets the same bed).
particleSet fillRegion
(
    const dictionary& fd,
    const particleKind& kind,
    const particleLocator& locator,
    placedSpheres& placedAll
)
{
    keywordReader kr(fd, propertiesKeywords::fill());
    const label n = kr.get<label>("number");
    const label seed = kr.get<label>("seed");
    const std::string which = kind.name == "particles" ? "" : " " + kind.name;
    Info<< "thermalDEM: particles" << which.c_str() << ".fill: " << kr.str().c_str() << nl;
    if (n < 1)
    {
        FatalIOErrorInFunction(fd)
            << "fill number " << n << " is not valid; expected a whole number >= 1" << nl
            << exit(FatalIOError);
    }
    scalarField d(n);
    scalar solid = 0;
    forAll(d, j)
    {
        d[j] = kind.diameter(j);
        solid += constant::mathematical::pi/6*pow3(d[j]);
    }
    std::ostringstream sizes;
    if (kind.size.isFixed()) sizes << "d " << d[0];
    else sizes << "d " << kind.size.smallest() << " to " << kind.size.largest();
    requireFillable(fd, n, solid, sizes.str());
    // centres at least the kind's largest radius inside the box
    const scalar rBox = 0.5*kind.size.largest();
    const vector lo = kr.get<vector>("min") + vector::uniform(rBox);
    const vector hi = kr.get<vector>("max") - vector::uniform(rBox);
    std::uint64_t state = seed;
    auto uniform = [&state]()
    {
        state = state*6364136223846793005ULL + 1442695040888963407ULL;     // Knuth's MMIX LCG
        return double(state >> 11)*0x1.0p-53;
    };
    DynamicList<point> placed(n);
    const label maxTries = 1000*n;
    label tries = 0;
    // Candidates are drawn in chunks; a candidate is in the mesh when some rank's cells hold
    // it (every rank tests the chunk at once; on one rank the combination does nothing).
    // Every rank draws the whole sequence and keeps every sphere, so the bed is the same on
    // any number of ranks. Each candidate takes three numbers, for z, y and x in that order
    // (the order of the serial draw of earlier versions, whose beds are kept).
    const label chunk = 4096;
    List<point> cand;
    boolList inMesh;
    label next = 0;
    while (placed.size() < n && tries++ < maxTries)
    {
        if (next == cand.size())
        {
            cand.setSize(chunk);
            inMesh.setSize(chunk);
            forAll(cand, k)
            {
                const scalar c = uniform(), b = uniform(), a = uniform();
                cand[k] = point
                (
                    lo.x() + (hi.x() - lo.x())*a,
                    lo.y() + (hi.y() - lo.y())*b,
                    lo.z() + (hi.z() - lo.z())*c
                );
                inMesh[k] = locator.treeFindCell(cand[k]) >= 0;
            }
            Pstream::listCombineGather(inMesh, orEqOp<bool>());
            Pstream::listCombineScatter(inMesh);
            next = 0;
        }
        const point p = cand[next];
        const bool inside = inMesh[next++];
        const scalar rp = 0.5*d[placed.size()];
        if (!inside || !placedAll.free(p, rp)) continue;
        placedAll.add(p, rp);
        placed.append(p);
    }
    if (placed.size() < n)
    {
        FatalIOErrorInFunction(fd)
            << "could place only " << placed.size() << " of number " << n
            << " particles of " << sizes.str().c_str() << " without overlap in the box min "
            << fd.get<vector>("min") << " max " << fd.get<vector>("max") << nl
            << "    Random filling jams near a solid fraction of 0.3: use a larger box"
            << " and let the particles settle" << nl << exit(FatalIOError);
    }
    Info<< "thermalDEM: filled " << n << " particles"
        << (kind.name == "particles" ? std::string() : " of " + kind.name).c_str()
        << " at random into the box" << nl;
    particleSet s;
    s.x = vectorField(std::move(placed));
    s.d = d;
    s.id = identity(n);
    return s;
}


// Keep the particles whose centres this rank's cells hold (all of them on one rank, where
// every particle placed is in the mesh)
void keepLocal(particleSet& s, const particleLocator& locator)
{
    const label nAll = s.x.size();
    label k = 0;
    forAll(s.x, i)
    {
        if (locator.treeFindCell(s.x[i]) < 0) continue;
        s.x[k] = s.x[i]; s.v[k] = s.v[i]; s.omega[k] = s.omega[i];
        s.d[k] = s.d[i]; s.T[k] = s.T[i]; s.id[k] = s.id[i]; s.kind[k] = s.kind[i];
        ++k;
    }
    s.x.setSize(k); s.v.setSize(k); s.omega.setSize(k);
    s.d.setSize(k); s.T.setSize(k); s.id.setSize(k); s.kind.setSize(k);
    const label nKept = returnReduce(k, sumOp<label>());
    if (nKept != nAll)
    {
        const std::string which = unplacedIds(nAll, s.id);
        FatalErrorInFunction
            << nKept << " of " << nAll << " particles were found in the ranks' cells:"
            << which.c_str() << nl << exit(FatalError);
    }
}


// A restart must have the kinds the cloud was written with, by name and in order (the kind
// field holds their numbers); kinds added after them are new
void requireWrittenKinds(const fvMesh& mesh, const word& cloudName, const List<particleKind>& kinds)
{
    const wordList written = cloudIO::writtenKinds(mesh, cloudName);
    const wordList now = kindNames(kinds);
    bool same = written.size() <= now.size();
    forAll(written, k) same = same && written[k] == now[k];
    if (!same)
    {
        FatalErrorInFunction
            << "restart at t = " << mesh.time().timeName() << ": the cloud " << cloudName
            << " was written with the particle kinds " << written << ", but particles {} now"
            << " has " << now << nl
            << "    Keep the kinds' names and order of the run that wrote it (a kind may be"
            << " added after them)" << nl << exit(FatalError);
    }
    // A kind added after the written ones enters by injection only: a fill or positions file
    // of its own would not be placed at a restart, and is refused rather than ignored
    // (a marker written before kinds were kept lists none: all of the one kind, checked above)
    for (label k = written.size(); !written.empty() && k < kinds.size(); ++k)
    {
        const dictionary& kd = *kinds[k].dict;
        const word src = kd.found("fill") ? "fill" : "positionsFile";
        if (kd.found(src))
        {
            FatalIOErrorInFunction(kd)
                << "particles " << kinds[k].name << " " << src << ": the kind is new at the"
                << " restart from t = " << mesh.time().timeName() << " (the cloud " << cloudName
                << " was written with " << written << "), and its " << src << " would not"
                << " be placed" << nl
                << "    A kind added at a restart enters by injection only: remove its " << src
                << " and name it in injection {}, or start the case again from its first time"
                << nl << exit(FatalIOError);
        }
    }
}

} // namespace


Foam::autoPtr<Foam::cloudIO::restartState> Foam::addParticles
(
    const fvMesh& mesh,
    const List<particleKind>& kinds,
    const wordList& injectedKinds,
    const word& cloudName,
    const particleLocator& locator,
    thermalDEM::System& sys
)
{
    autoPtr<cloudIO::restartState> restart;
    particleSet s;
    const fileName cloudDir =
        mesh.time().path()/mesh.time().timeName()/cloud::prefix/cloudName;
    // A restart when any rank's cloud was written: a rank whose subdomain held no particle
    // has no positions file of its own (or no lagrangian folder at all, from decomposePar),
    // and every rank must take the same branch, since the others read collectively.
    const bool written =
        isFile(cloudDir/"positions") || isFile(cloudDir/"coordinates")
     || isFile(cloudDir/"position");
    // The marker written last counts the particles of all ranks: a cloud missing on one rank
    // (deleted, or a write cut short) is not taken for an empty rank.
    const label nWritten = cloudIO::writtenParticles(mesh, cloudName);
    if (returnReduce(written, orOp<bool>()) || nWritten >= 0)
    {
        if (nWritten < 0) restartChecks::refuseUnfinishedWrite(mesh, cloudName);
        if (nWritten >= 0) requireWrittenKinds(mesh, cloudName, kinds);
        s = readCloud(mesh, cloudName, cloudDir, nWritten >= 0, kinds, restart);
        restartChecks::requireAllRead(mesh, cloudName, s.x.size(), nWritten);
        restartChecks::warnInexactRestart(mesh);
    }
    else
    {
        restartChecks::refuseFreshStartAfterFirstTime(mesh, cloudName);
        restartChecks::refuseCouplingFields(mesh);
        // each kind in turn, ids numbered on from the kinds before it; the fills of all kinds
        // place their spheres without overlapping one another
        placedSpheres placed(largestDiameter(kinds));
        label nBefore = 0;
        forAll(kinds, k)
        {
            const particleKind& kind = kinds[k];
            const dictionary& kd = *kind.dict;
            requireSmallerThanMesh(mesh, kd, kind.size.largest());
            particleSet ks;
            label nAll = 0;
            if (!kd.found("fill") && !kd.found("positionsFile"))
            {
                if (!injectedKinds.found(kind.name))
                {
                    FatalIOErrorInFunction(kd)
                        << "particles " << kind.name << " has neither fill nor positionsFile,"
                        << " and no entry of injection {} names it" << nl
                        << "    Give it fill { ... } or positionsFile <file> for the particles"
                        << " of the start, or inject it (injection { <name> { kind "
                        << kind.name << "; ... } })" << nl << exit(FatalIOError);
                }
                Info<< "thermalDEM: particles " << kind.name << ": " << kind.log.c_str()
                    << ", injected only" << nl;
                continue;
            }
            if (kd.found("fill") && kd.found("positionsFile"))
            {
                FatalIOErrorInFunction(kd)
                    << "particles " << kind.name << " has both fill and positionsFile"
                    << " (positionsFile " << kd.get<word>("positionsFile") << "); expected one"
                    << " of them" << nl
                    << "    For particles from both, make two kinds of the same material"
                    << nl << exit(FatalIOError);
            }
            if (kd.found("fill"))
            {
                ks = fillRegion(kd.subDict("fill"), kind, locator, placed);
                nAll = ks.x.size();
                ks.atRest(kind, k);
                keepLocal(ks, locator);
            }
            else
            {
                ks = readPositionsFile(mesh, kd, locator);
                ks.d.setSize(ks.x.size());
                forAll(ks.d, i) ks.d[i] = kind.diameter(ks.id[i]);
                ks.atRest(kind, k);
                nAll = returnReduce(ks.x.size(), sumOp<label>());
            }
            for (label& i : ks.id) i += nBefore;
            nBefore += nAll;
            s.append(ks);
            std::string line = "thermalDEM: particles";
            if (kinds.size() > 1) line += " " + kind.name;
            line += ": " + kind.log;
            if (kd.found("positionsFile")) line += ", positionsFile " + kd.get<word>("positionsFile");
            Info<< line.c_str() << nl;
        }
    }

    for (label i = 0; i < s.x.size(); ++i)
    {
        thermalDEM::ParticleInit pi;
        pi.gid = s.id[i];
        pi.x = toVec3(s.x[i]);
        pi.v = toVec3(s.v[i]);
        pi.omega = toVec3(s.omega[i]);
        pi.radius = 0.5*s.d[i];
        pi.T = s.T[i];
        pi.kind = s.kind[i];
        pi.material = kinds[s.kind[i]].material;
        sys.addParticle(pi);
    }
    return restart;
}
