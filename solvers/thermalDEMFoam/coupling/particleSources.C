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

namespace
{

using namespace Foam;

// A value of particles {} that the particles divide by or take as a temperature: finite, > 0
scalar positive(const dictionary& pd, keywordReader& r, const word& key, const char* unit)
{
    const scalar v = r.get<scalar>(key);
    if (!(std::isfinite(v) && v > 0))
    {
        FatalIOErrorInFunction(pd)
            << "particles " << key << " " << v << " is not valid; expected a finite value > 0 "
            << unit << nl << exit(FatalIOError);
    }
    return v;
}


// The particles' temperature: > 0 and at most thermalDEM::maxTemperature (a larger value is
// a typing error; no solid is known that hot)
scalar temperature(const dictionary& pd, keywordReader& r)
{
    const scalar T = positive(pd, r, "T", "[K]");
    if (T > thermalDEM::maxTemperature)
    {
        FatalIOErrorInFunction(pd)
            << "particles T " << T << " is not valid; expected a finite value > 0 [K] and at"
            << " most " << thermalDEM::maxTemperature << " K" << nl
            << "    (no solid is known to stay solid above about 4200 K, the highest melting"
            << " points, of refractory carbides)" << nl << exit(FatalIOError);
    }
    return T;
}


// The initial state of the particles, one entry each
struct particleSet
{
    vectorField x, v, omega;
    scalarField d, T;
    labelList id;

    // at rest, all of diameter d0 and temperature T0
    void uniform(scalar d0, scalar T0)
    {
        v.setSize(x.size(), Zero);
        omega.setSize(x.size(), Zero);
        d.setSize(x.size(), d0);
        T.setSize(x.size(), T0);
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
            << "    Give it the particles' centres, or remove constant/thermalDEMProperties"
            << " to solve the fluid alone" << nl << exit(FatalIOError);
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
// (minutes for a million). Refused at once, against the whole box min..max.
void requireFillable(const dictionary& fd, label n, scalar r)
{
    const scalar saturation = 0.3841;
    const vector span = fd.get<vector>("max") - fd.get<vector>("min");
    const scalar box = cmptProduct(span);
    const scalar solid = n*4.0/3.0*constant::mathematical::pi*pow3(r);
    if (!(box > 0) || solid > saturation*box)
    {
        FatalIOErrorInFunction(fd)
            << "fill number " << n << " of d " << 2*r << " in the box min "
            << fd.get<vector>("min") << " max " << fd.get<vector>("max")
            << " is a solid fraction of " << (box > 0 ? solid/box : GREAT)
            << ": random filling cannot exceed " << saturation << " (its saturation)" << nl
            << "    Use a larger box (or fewer particles) and let the particles settle" << nl
            << exit(FatalIOError);
    }
}


// Random sequential addition: uniform random centres in the box, kept when they overlap no
// particle placed before and lie in the mesh. Deterministic for a given seed (its own 64-bit
// generator, not the library's distributions, so every machine gets the same bed).
vectorField fillRegion(const dictionary& fd, scalar r, const particleLocator& locator)
{
    keywordReader kr(fd, propertiesKeywords::fill());
    const vector lo = kr.get<vector>("min") + vector::uniform(r);
    const vector hi = kr.get<vector>("max") - vector::uniform(r);
    const label n = kr.get<label>("number");
    const label seed = kr.get<label>("seed");
    Info<< "thermalDEM: particles.fill: " << kr.str().c_str() << nl;
    requireFillable(fd, n, r);
    if (n < 1)
    {
        FatalIOErrorInFunction(fd)
            << "fill number " << n << " is not valid; expected a whole number >= 1" << nl
            << exit(FatalIOError);
    }
    std::uint64_t state = seed;
    auto uniform = [&state]()
    {
        state = state*6364136223846793005ULL + 1442695040888963407ULL;     // Knuth's MMIX LCG
        return double(state >> 11)*0x1.0p-53;
    };
    const scalar cell = 2*r;
    auto key = [&](const vector& p)
    {
        return std::array<long, 3>
        {
            long(std::floor(p.x()/cell)), long(std::floor(p.y()/cell)), long(std::floor(p.z()/cell))
        };
    };
    std::map<std::array<long, 3>, std::vector<label>> grid;
    DynamicList<point> placed(n);
    const label maxTries = 1000*n;
    label tries = 0;
    // In parallel a candidate is in the mesh when some rank's cells hold it: candidates are
    // drawn in chunks and tested by every rank at once. This branch stays: the serial draw
    // below takes the three numbers in the order the compiler evaluates point's arguments
    // (GCC: z, y, x), the chunked draw in x, y, z, so the two give different beds; one code
    // path would change the bed of one of them.
    const bool par = Pstream::parRun();
    const label chunk = par ? 4096 : 1;
    List<point> cand;
    boolList inMesh;
    label next = 0;
    while (placed.size() < n && tries++ < maxTries)
    {
        if (par && next == cand.size())
        {
            cand.setSize(chunk);
            inMesh.setSize(chunk);
            forAll(cand, k)
            {
                const scalar a = uniform(), b = uniform(), c = uniform();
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
        const point p = par ? cand[next] : point
        (
            lo.x() + (hi.x() - lo.x())*uniform(),
            lo.y() + (hi.y() - lo.y())*uniform(),
            lo.z() + (hi.z() - lo.z())*uniform()
        );
        const bool inside = par ? inMesh[next++] : true;
        const auto k = key(p);
        bool free = true;
        for (long a = -1; a <= 1 && free; ++a)
        for (long b = -1; b <= 1 && free; ++b)
        for (long c = -1; c <= 1 && free; ++c)
        {
            auto it = grid.find({k[0] + a, k[1] + b, k[2] + c});
            if (it == grid.end()) continue;
            for (label j : it->second)
            {
                if (magSqr(placed[j] - p) < sqr(2*r)) { free = false; break; }
            }
        }
        if (!free || !inside || (!par && locator.treeFindCell(p) < 0)) continue;
        grid[k].push_back(placed.size());
        placed.append(p);
    }
    if (placed.size() < n)
    {
        FatalIOErrorInFunction(fd)
            << "could place only " << placed.size() << " of number " << n
            << " particles of d " << 2*r << " without overlap in the box min "
            << fd.get<vector>("min") << " max " << fd.get<vector>("max") << nl
            << "    Random filling jams near a solid fraction of 0.3: use a larger box"
            << " and let the particles settle" << nl << exit(FatalIOError);
    }
    Info<< "thermalDEM: filled " << n << " particles at random into the box" << nl;
    return vectorField(std::move(placed));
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
        s.d[k] = s.d[i]; s.T[k] = s.T[i]; s.id[k] = s.id[i];
        ++k;
    }
    s.x.setSize(k); s.v.setSize(k); s.omega.setSize(k);
    s.d.setSize(k); s.T.setSize(k); s.id.setSize(k);
    const label nKept = returnReduce(k, sumOp<label>());
    if (nKept != nAll)
    {
        const std::string which = unplacedIds(nAll, s.id);
        FatalErrorInFunction
            << nKept << " of " << nAll << " particles were found in the ranks' cells:"
            << which.c_str() << nl << exit(FatalError);
    }
}

} // namespace


Foam::autoPtr<Foam::cloudIO::restartState> Foam::addParticles
(
    const fvMesh& mesh,
    const dictionary& dict,
    const word& cloudName,
    const particleLocator& locator,
    thermalDEM::System& sys
)
{
    const dictionary& pd = dict.subDict("particles");
    keywordReader r(pd, propertiesKeywords::particles());
    const word matName = r.get<word>("material");
    const int material = sys.materials().index(matName);
    if (material < 0)
    {
        FatalIOErrorInFunction(pd)
            << "unknown material " << matName << nl
            << "    Valid materials are: " << dict.subDict("materials").sortedToc()
            << nl << exit(FatalIOError);
    }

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
        s = readCloud(mesh, cloudName, cloudDir, nWritten >= 0, restart);
        restartChecks::requireAllRead(mesh, cloudName, s.x.size(), nWritten);
        restartChecks::warnInexactRestart(mesh);
    }
    else
    {
        restartChecks::refuseFreshStartAfterFirstTime(mesh, cloudName);
        restartChecks::refuseCouplingFields(mesh);
        const scalar d = positive(pd, r, "d", "[m]"), T = temperature(pd, r);
        requireSmallerThanMesh(mesh, pd, d);
        if (pd.found("fill"))
        {
            s.x = fillRegion(pd.subDict("fill"), 0.5*d, locator);
            s.id = identity(s.x.size());
            s.uniform(d, T);
            keepLocal(s, locator);
        }
        else
        {
            s = readPositionsFile(mesh, pd, locator);
            s.uniform(d, T);
            r.add("positionsFile", pd.get<word>("positionsFile"), true);
        }
    }

    Info<< "thermalDEM: particles: " << r.str().c_str() << nl;
    for (label i = 0; i < s.x.size(); ++i)
    {
        thermalDEM::ParticleInit pi;
        pi.gid = s.id[i];
        pi.x = toVec3(s.x[i]);
        pi.v = toVec3(s.v[i]);
        pi.omega = toVec3(s.omega[i]);
        pi.radius = 0.5*s.d[i];
        pi.T = s.T[i];
        pi.material = material;
        sys.addParticle(pi);
    }
    return restart;
}
