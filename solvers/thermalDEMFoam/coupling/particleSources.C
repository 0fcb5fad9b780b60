#include "particleSources.H"
#include "vectorConversion.H"

#include "IFstream.H"
#include "labelIOField.H"
#include "passiveParticleCloud.H"
#include "scalarIOField.H"
#include "vectorIOField.H"

#include <array>
#include <map>

namespace
{

using namespace Foam;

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
particleSet readCloud
(
    const fvMesh& mesh,
    const word& cloudName,
    const fileName& cloudDir,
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
    if (isFile(cloudDir/"position"))
    {
        s.x = vectorIOField(read("position"));
        restart = cloudIO::readRestartState(c, cloudDir, cloudName);
    }
    if (s.x.size() != s.d.size() || s.x.size() != s.v.size())
    {
        FatalErrorInFunction
            << "restart from " << cloudDir << ": the cloud's positions hold "
            << s.x.size() << " particles but d holds " << s.d.size() << " and U "
            << s.v.size() << nl
            << "    (a cloud written without OpenFOAM's 'coordinates' file, or a"
            << " truncated write?)" << nl << exit(FatalError);
    }
    Info<< "thermalDEM: restarting " << s.x.size() << " particles from " << cloudDir << nl;
    return s;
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
        FatalIOErrorInFunction(pd)
            << nKept << " of the " << nAll << " particles of " << f << " were found"
            << " in the ranks' cells (a particle outside the mesh, or on a processor"
            << " face found by two ranks)" << nl << exit(FatalIOError);
    }
    return s;
}


// Random sequential addition: uniform random centres in the box, kept when they overlap no
// particle placed before and lie in the mesh. Deterministic for a given seed (its own 64-bit
// generator, not the library's distributions, so every machine gets the same bed).
vectorField fillRegion(const dictionary& fd, scalar r, const particleLocator& locator)
{
    const vector lo = fd.get<vector>("min") + vector::uniform(r);
    const vector hi = fd.get<vector>("max") - vector::uniform(r);
    const label n = fd.get<label>("number");
    std::uint64_t state = fd.getOrDefault<label>("seed", 1);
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
        FatalErrorInFunction
            << nKept << " of " << nAll << " particles were found in the ranks' cells"
            << " (a particle outside the mesh, or on a processor face found by two ranks)"
            << nl << exit(FatalError);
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
    const word matName = pd.get<word>("material");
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
    if (returnReduce(written, orOp<bool>()))
    {
        s = readCloud(mesh, cloudName, cloudDir, restart);
    }
    else if (pd.found("fill"))
    {
        s.x = fillRegion(pd.subDict("fill"), 0.5*pd.get<scalar>("d"), locator);
        s.id = identity(s.x.size());
        s.uniform(pd.get<scalar>("d"), pd.get<scalar>("T"));
        keepLocal(s, locator);
    }
    else
    {
        s = readPositionsFile(mesh, pd, locator);
        s.uniform(pd.get<scalar>("d"), pd.get<scalar>("T"));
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
        pi.material = material;
        sys.addParticle(pi);
    }
    return restart;
}
