#include "thermalDEMCloud.H"

#include "wallPolyPatch.H"
#include "wallFvPatch.H"
#include "vectorIOField.H"
#include "scalarIOField.H"
#include "passiveParticleCloud.H"
#include "labelIOField.H"
#include "OFstream.H"
#include "IFstream.H"

#include <array>
#include <fstream>
#include <map>

#include "common/error.hpp"
#include "exchange/particleForces.hpp"
#include "exchange/revVoidFraction.hpp"

#include <cmath>
#include <sstream>

// * * * * * * * * * * * * * * * Local helpers  * * * * * * * * * * * * * * //

namespace
{

thermalDEM::Vec3 toVec3(const Foam::vector& v) { return {v.x(), v.y(), v.z()}; }
Foam::vector toVector(const thermalDEM::Vec3& v) { return Foam::vector(v.x, v.y, v.z); }
thermalDEM::exchange::Vector toArray(const thermalDEM::Vec3& v) { return {v.x, v.y, v.z}; }

// A word keyword whose value must be one of a library Selector's names.
template<class Value>
Value selectFrom
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const thermalDEM::Selector<Value>& models,
    const Foam::word& deflt = Foam::word::null
)
{
    const Foam::word name =
        deflt.empty() ? dict.get<Foam::word>(key) : dict.getOrDefault<Foam::word>(key, deflt);
    try
    {
        return models.select(name);
    }
    catch (const thermalDEM::InputError&)
    {
        FatalIOErrorInFunction(dict)
            << "Unknown " << key << " " << name << nl
            << "    Valid " << key << "s are: " << models.names() << nl
            << Foam::exit(Foam::FatalIOError);
    }
    return models.select(name);   // not reached
}

// A field of the cloud at the current time, computed (not read), written when it means
// something for this run.
Foam::IOobject fieldIO(const Foam::fvMesh& mesh, const Foam::word& name, bool write)
{
    return Foam::IOobject
    (
        name, mesh.time().timeName(), mesh, Foam::IOobject::NO_READ,
        write ? Foam::IOobject::AUTO_WRITE : Foam::IOobject::NO_WRITE
    );
}


// Fluid fraction on the boundary: zeroGradient on walls (the bed touches them); 1 on inlets
// and outlets, which lie outside the bed, so that a velocity given there is the superficial
// velocity (alphaPhi = phi). Constraint patches (processor, empty) take their own type.
Foam::wordList alphaPatchTypes(const Foam::fvMesh& mesh)
{
    Foam::wordList types(mesh.boundary().size());
    forAll(types, patchi)
    {
        types[patchi] =
            Foam::isA<Foam::wallFvPatch>(mesh.boundary()[patchi])
          ? Foam::zeroGradientFvPatchScalarField::typeName
          : Foam::fixedValueFvPatchScalarField::typeName;
    }
    return types;
}

} // namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::thermalDEMCloud::thermalDEMCloud
(
    const volVectorField& U,
    const volScalarField& p,
    const volScalarField* T,
    const fluidProperties& fluid,
    const uniformDimensionedVectorField& g
)
:
    mesh_(U.mesh()),
    U_(U),
    p_(p),
    T_(T),
    fluid_(fluid),
    g_(g.value()),
    active_
    (
        IOobject
        (
            "thermalDEMProperties", mesh_.time().constant(), mesh_, IOobject::MUST_READ
        ).typeHeaderOk<IOdictionary>(true)
    ),
    alpha_
    (
        fieldIO(mesh_, "alpha", active_),
        mesh_,
        dimensionedScalar("one", dimless, 1),
        alphaPatchTypes(U.mesh())
    ),
    Kd_
    (
        fieldIO(mesh_, "dragCoefficient", active_),
        mesh_,
        dimensionedScalar(dimDensity/dimTime, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    Fd_
    (
        fieldIO(mesh_, "dragSource", active_),
        mesh_,
        dimensionedVector(dimForce/dimVolume, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    KT_
    (
        fieldIO(mesh_, "heatExchangeCoefficient", active_ && T_),
        mesh_,
        dimensionedScalar(dimPower/dimVolume/dimTemperature, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    KTTp_
    (
        fieldIO(mesh_, "particleHeatSource", active_ && T_),
        mesh_,
        dimensionedScalar(dimPower/dimVolume, Zero),
        zeroGradientFvPatchScalarField::typeName
    )
{
    if (!active_)
    {
        Info<< "thermalDEM: no constant/thermalDEMProperties, no particles:"
            << " the fluid is solved alone (alpha = 1)" << nl << endl;
        return;
    }

    dict_.reset
    (
        new IOdictionary
        (
            IOobject
            (
                "thermalDEMProperties", mesh_.time().constant(), mesh_,
                IOobject::MUST_READ, IOobject::NO_WRITE
            )
        )
    );
    // face-plane point-in-cell tests: exact for the convex cells of a block mesh, and several
    // times cheaper than the default tet decomposition (every particle and divided point
    // is located every step)
    search_.reset(new meshSearch(mesh_, polyMesh::FACE_PLANES));
    localBox_ = boundBox(mesh_.points(), false);
    localBox_.inflate(1e-6);

    startTimeIndex_ = mesh_.time().startTimeIndex();
    readSettings();
    checkSubSteps(mesh_.time().deltaTValue());
    buildSystem();

    // Initial state: void fraction and coefficients for the first step
    locate();
    voidFraction();

    // A restart continues the coupling where it stopped: the fluid fraction the last step
    // used (the old time of the next) and the drag impulses it deposited
    auto readIfPresent = [&](auto& field)
    {
        using fieldType = std::decay_t<decltype(field)>;
        IOobject io
        (
            field.name(), mesh_.time().timeName(), mesh_, IOobject::MUST_READ,
            IOobject::NO_WRITE, false
        );
        if (io.typeHeaderOk<fieldType>(true))
        {
            field == fieldType(io, mesh_);
            Info<< "thermalDEM: restart reads " << field.name() << nl;
        }
    };
    readIfPresent(alpha_);
    readIfPresent(Fd_);
}


// * * * * * * * * * * * * * * * Set-up  * * * * * * * * * * * * * * * * * //

void Foam::thermalDEMCloud::fail(const std::string& msg) const
{
    FatalIOErrorInFunction(dict_())
        << msg.c_str() << nl << exit(FatalIOError);
    std::abort();
}


void Foam::thermalDEMCloud::readSettings()
{
    const dictionary& d = dict_();
    using namespace thermalDEM::exchange;

    cloudName_ = d.getOrDefault<word>("cloudName", "thermalDEMCloud");
    demDeltaT_ = d.get<scalar>("demDeltaT");
    if (!(demDeltaT_ > 0))
    {
        FatalIOErrorInFunction(d)
            << "demDeltaT " << demDeltaT_ << " is not valid; expected a time step > 0 [s]"
            << nl << exit(FatalIOError);
    }
    alphaMin_ = d.getOrDefault<scalar>("alphaMin", 0.2);
    // frozen: particles held where they are (a fixed porous bed); exchange still computed
    frozen_ = d.subDict("particles").getOrDefault<bool>("frozen", false);

    drag_ = selectFrom(d, "dragModel", dragLaws());
    const word dragName = d.get<word>("dragModel");
    const dictionary& dragDict = d.optionalSubDict(dragName + "Coeffs");
    dragCoeffs_.chi = dragDict.getOrDefault<scalar>("chi", dragCoeffs_.chi);
    Info<< "thermalDEM: dragModel " << dragName << " (chi " << dragCoeffs_.chi << ")" << nl;

    nusselt_ = selectFrom(d, "convectionModel", convectionLaws(), "Gunn");
    mapping_ = selectFrom(d, "cellVoidFraction", cellMappings(), "centre");

    const word pvf = d.getOrDefault<word>("particleVoidFraction", "cell");
    if (pvf == "REV")
    {
        revVoidFraction_ = true;
        revRadius_ = d.subDict("REVCoeffs").get<scalar>("radius");
    }
    else if (pvf != "cell")
    {
        FatalIOErrorInFunction(d)
            << "Unknown particleVoidFraction " << pvf << nl
            << "    Valid particleVoidFractions are: (REV cell)" << nl << exit(FatalIOError);
    }
    Info<< "thermalDEM: convectionModel " << d.getOrDefault<word>("convectionModel", "Gunn")
        << ", cellVoidFraction " << d.getOrDefault<word>("cellVoidFraction", "centre")
        << ", particleVoidFraction " << pvf << ", alphaMin " << alphaMin_ << nl;
}


void Foam::thermalDEMCloud::buildSystem()
{
    const dictionary& d = dict_();

    // Materials, in the order written
    thermalDEM::MaterialTable mats;
    const dictionary& matDict = d.subDict("materials");
    for (const entry& e : matDict)
    {
        if (!e.isDict()) continue;
        const dictionary& m = e.dict();
        thermalDEM::Material mat;
        mat.name = e.keyword();
        mat.E = m.get<scalar>("E");
        mat.Ereal = m.getOrDefault<scalar>("Ereal", 0);
        mat.nu = m.get<scalar>("nu");
        mat.rho = m.get<scalar>("rho");
        mat.e = m.get<scalar>("e");
        mat.mu = m.get<scalar>("mu");
        mat.muRoll = m.getOrDefault<scalar>("muRoll", 0);
        mat.lambda = m.get<scalar>("lambda");
        mat.cp = m.get<scalar>("Cp");
        mats.add(mat);
    }
    if (mats.size() == 0)
    {
        FatalIOErrorInFunction(matDict)
            << "no material defined in materials { <name> { E; nu; rho; e; mu; lambda; Cp; } }"
            << nl << exit(FatalIOError);
    }

    thermalDEM::DEMSettings s;
    s.dt = demDeltaT_;
    s.gravity = toVec3(g_);
    s.skin = d.getOrDefault<scalar>("skin", 0);
    s.rollingFriction = d.getOrDefault<bool>("rollingFriction", false);
    s.conduction = d.getOrDefault<bool>("conduction", true);
    s.conductionCorrection = d.getOrDefault<word>("conductionCorrection", "none");
    s.temperatureIntegrator = d.getOrDefault<word>("temperatureIntegrator", "exponential");
    s.frictionalHeating = d.getOrDefault<bool>("frictionalHeating", false);
    s.impactHeating = d.getOrDefault<bool>("impactHeating", false);
    s.maxImpactSpeed = d.getOrDefault<scalar>("maxImpactSpeed", 0);
    s.allowUnstableTimeStep = d.getOrDefault<bool>("allowUnstableTimeStep", false);
    s.log = [](const std::string& line) { Info<< "thermalDEM: " << line.c_str() << nl; };
    if (Pstream::parRun())
    {
        // ghosts follow their owners every sub-step (coupling/thermalDEMCloudParallel.C)
        s.afterDrift = [this]() { refreshGhosts(); };
    }

    try
    {
        sys_.reset(new thermalDEM::System(mats, s));
        addWalls();
        addParticles();
        const bool restart = restart_.valid();
        if (Pstream::parRun())
        {
            setUpDomains();
            exchangeGhosts();
        }
        sys_->initialise();
        restoreRestartState();
        if (Pstream::parRun() && restart) syncGhostHistory();
    }
    catch (const thermalDEM::InputError& err)
    {
        fail(err.what());
    }
    catch (const std::exception& err)
    {
        fail(err.what());
    }

    const auto& P = sys_->particles();
    cell_.assign(P.size(), -1);
    Info<< "thermalDEM: " << P.nOwned << " particles, " << sys_->meshes().size()
        << " wall patches, demDeltaT " << demDeltaT_ << nl << endl;
}


void Foam::thermalDEMCloud::addWalls()
{
    const dictionary& wallsDict = dict_().subDict("walls");
    const auto& mats = sys_->materials();

    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        // Wall patches are DEM walls, and must have an entry (regular expressions allowed).
        // Other patches (an inlet that is also the distributor plate) are DEM walls only
        // when named literally in walls {}.
        const dictionary* wd = nullptr;
        if (isA<wallPolyPatch>(pp))
        {
            wd = wallsDict.findDict(pp.name(), keyType::REGEX);
            if (!wd)
            {
                FatalIOErrorInFunction(wallsDict)
                    << "wall patch " << pp.name() << " has no entry in walls {}" << nl
                    << "    Give it one: " << pp.name()
                    << " { material <name>; rigid yes; thermal adiabatic; }"
                    << " or thermal fixedTemperature; T <K>;" << nl
                    << "    (regular expressions allowed; entries: " << wallsDict.toc() << ")"
                    << nl << exit(FatalIOError);
            }
        }
        else
        {
            wd = wallsDict.findDict(pp.name(), keyType::LITERAL);
            if (!wd) continue;
        }

        thermalDEM::TriangleWall w;
        w.name = pp.name();
        const word matName = wd->get<word>("material");
        w.material = mats.index(matName);
        if (w.material < 0)
        {
            FatalIOErrorInFunction(*wd)
                << "unknown material " << matName << " for wall " << pp.name() << nl
                << "    Valid materials are: " << dict_().subDict("materials").sortedToc()
                << nl << exit(FatalIOError);
        }
        w.rigid = wd->getOrDefault<bool>("rigid", true);
        const word thermal = wd->getOrDefault<word>("thermal", "adiabatic");
        if (thermal == "fixedTemperature")
        {
            w.thermal.adiabatic = false;
            w.thermal.T = wd->get<scalar>("T");
        }
        else if (thermal != "adiabatic")
        {
            FatalIOErrorInFunction(*wd)
                << "Unknown thermal " << thermal << " for wall " << pp.name() << nl
                << "    Valid thermals are: (adiabatic fixedTemperature)" << nl
                << exit(FatalIOError);
        }

        pointField pts(pp.localPoints());
        faceList faces(pp.localFaces());
        if (Pstream::parRun()) gatherPatch(pp, pts, faces);

        // plane yes: the patch is made of a few flat sides (a slab's faces, a box's walls):
        // each becomes an infinite plane, far cheaper than its triangles. The particles must
        // meet only the part of each plane that the patch covers.
        if (wd->getOrDefault<bool>("plane", false))
        {
            addPlanes(pp.name(), pts, faces, w);
            continue;
        }

        // The patch's faces, fan-triangulated from their first point
        for (const point& x : pts) w.vertices.push_back(toVec3(x));
        for (const face& f : faces)
        {
            for (label k = 1; k + 1 < f.size(); ++k)
            {
                w.triangles.push_back({int(f[0]), int(f[k]), int(f[k + 1])});
            }
        }
        sys_->addWall(w);
    }
}


void Foam::thermalDEMCloud::addPlanes
(
    const word& name,
    const pointField& pts,
    const faceList& faces,
    const thermalDEM::TriangleWall& w
)
{
    // Group the faces (the whole patch, gathered from every rank in parallel) by plane: unit
    // normal into the domain and offset n.x, to 1e-9 of the patch's size; more than six
    // planes is not a set of flat sides.
    const scalar tol = 1e-9*max(mag(boundBox(pts).span()), SMALL);
    struct plane { vector n; scalar offset; point x; };
    std::vector<plane> planes;
    for (const face& f : faces)
    {
        const vector n = -f.unitNormal(pts);        // boundary normals point outwards
        const point x = f.centre(pts);
        bool found = false;
        for (const plane& q : planes)
        {
            if (mag(n - q.n) < 1e-9 && mag((n & x) - q.offset) < tol) { found = true; break; }
        }
        if (!found) planes.push_back({n, n & x, x});
        if (planes.size() > 6)
        {
            FatalIOErrorInFunction(dict_().subDict("walls"))
                << "patch " << name << " is not made of flat sides (more than 6 planes)"
                << " but has plane yes" << nl << "    Remove plane yes to use its faces"
                << nl << exit(FatalIOError);
        }
    }
    for (std::size_t k = 0; k < planes.size(); ++k)
    {
        thermalDEM::PlaneWall pw;
        pw.name = name + (planes.size() > 1 ? "_" + std::to_string(k) : "");
        pw.point = toVec3(planes[k].x);
        pw.normal = toVec3(planes[k].n);
        pw.material = w.material;
        pw.rigid = w.rigid;
        pw.thermal = w.thermal;
        sys_->addWall(pw);
    }
    Info<< "thermalDEM: wall patch " << name << ": " << label(planes.size())
        << " plane(s)" << nl;
}


void Foam::thermalDEMCloud::addParticles()
{
    const dictionary& pd = dict_().subDict("particles");
    const auto& mats = sys_->materials();
    const word matName = pd.get<word>("material");
    const int material = mats.index(matName);
    if (material < 0)
    {
        FatalIOErrorInFunction(pd)
            << "unknown material " << matName << nl
            << "    Valid materials are: " << dict_().subDict("materials").sortedToc()
            << nl << exit(FatalIOError);
    }

    // Restart: the particles written at the start time, else the initial positions file
    vectorField x, v, omega;
    scalarField d, T;
    labelList id;
    bool local = false;         // only this rank's particles read (else keepLocal below)
    const fileName cloudDir =
        mesh_.time().path()/mesh_.time().timeName()/cloud::prefix/cloudName_;
    if (isFile(cloudDir/"positions") || isFile(cloudDir/"coordinates"))
    {
        passiveParticleCloud c(mesh_, cloudName_, false);
        x.setSize(c.size());
        label i = 0;
        for (const passiveParticle& pp : c) x[i++] = pp.position();
        auto read = [&](const word& name) { return IOobject(name, mesh_.time().timeName(), c,
            IOobject::MUST_READ, IOobject::NO_WRITE); };
        v = vectorIOField(read("U"));
        omega = vectorIOField(read("omega"));
        d = scalarIOField(read("d"));
        T = scalarIOField(read("T"));
        id = labelIOField(read("id"));
        // exact state beyond OpenFOAM's barycentric positions, when written by us
        if (isFile(cloudDir/"position"))
        {
            x = vectorIOField(read("position"));
            restart_.reset(new restartState);
            restart_->f = vectorIOField(read("f"));
            restart_->torque = vectorIOField(read("torque"));
            restart_->Q = scalarIOField(read("Q"));
            // decomposePar does not split contactHistory: read the undecomposed case's
            // (records of particles not owned here are ignored by the restore)
            const fileName local = cloudDir/"contactHistory";
            const fileName global = mesh_.time().globalPath()/mesh_.time().timeName()
                /cloud::prefix/cloudName_/"contactHistory";
            if (isFile(local)) restart_->history = readContactHistory(local);
            else if (Pstream::parRun() && isFile(global))
            {
                restart_->history = readContactHistory(global);
            }
        }
        if (x.size() != d.size() || x.size() != v.size())
        {
            FatalErrorInFunction
                << "restart from " << cloudDir << ": the cloud's positions hold "
                << x.size() << " particles but d holds " << d.size() << " and U "
                << v.size() << nl
                << "    (a cloud written without OpenFOAM's 'coordinates' file, or a"
                << " truncated write?)" << nl << exit(FatalError);
        }
        Info<< "thermalDEM: restarting " << x.size() << " particles from " << cloudDir << nl;
    }
    else if (pd.found("fill"))
    {
        x = fillRegion(pd.subDict("fill"), 0.5*pd.get<scalar>("d"));
        v.setSize(x.size(), Zero);
        omega.setSize(x.size(), Zero);
        d.setSize(x.size(), pd.get<scalar>("d"));
        T.setSize(x.size(), pd.get<scalar>("T"));
        id = identity(x.size());
    }
    else
    {
        const word file = pd.get<word>("positionsFile");
        if (Pstream::parRun())
        {
            // the undecomposed case's constant/<file>, streamed: each rank keeps the
            // particles its cells hold as it reads, so that no rank holds all of them
            const fileName f = mesh_.time().globalPath()/mesh_.time().constant()/file;
            IFstream is(f);
            if (!is.good())
            {
                FatalIOErrorInFunction(pd) << "cannot read positionsFile " << f << nl
                    << exit(FatalIOError);
            }
            IOobject hdr(file, mesh_.time().constant(), mesh_);
            hdr.readHeader(is);
            const label nAll = readLabel(is);
            is.readBegin("positionsFile");
            DynamicList<point> kept;
            DynamicList<label> ids;
            for (label i = 0; i < nAll; ++i)
            {
                point p;
                is >> p;
                if (treeFindCell(p) >= 0) { kept.append(p); ids.append(i); }
            }
            is.readEnd("positionsFile");
            x.transfer(kept);
            id.transfer(ids);
            const label nKept = returnReduce(x.size(), sumOp<label>());
            if (nKept != nAll)
            {
                FatalIOErrorInFunction(pd)
                    << nKept << " of the " << nAll << " particles of " << f << " were found"
                    << " in the ranks' cells (a particle outside the mesh, or on a processor"
                    << " face found by two ranks)" << nl << exit(FatalIOError);
            }
        }
        else
        {
            vectorIOField pos
            (
                IOobject(file, mesh_.time().constant(), mesh_, IOobject::MUST_READ)
            );
            x = pos;
            id = identity(x.size());
        }
        v.setSize(x.size(), Zero);
        omega.setSize(x.size(), Zero);
        d.setSize(x.size(), pd.get<scalar>("d"));
        T.setSize(x.size(), pd.get<scalar>("T"));
        local = true;       // (serial: every particle is local)
    }

    if (Pstream::parRun() && !local && !restart_.valid() && !(isFile(cloudDir/"positions")
     || isFile(cloudDir/"coordinates")))
    {
        keepLocal(x, v, omega, d, T, id);
    }

    for (label i = 0; i < x.size(); ++i)
    {
        thermalDEM::ParticleInit pi;
        pi.gid = id[i];
        pi.x = toVec3(x[i]);
        pi.v = toVec3(v[i]);
        pi.omega = toVec3(omega[i]);
        pi.radius = 0.5*d[i];
        pi.T = T[i];
        pi.material = material;
        sys_->addParticle(pi);
    }
}


Foam::vectorField Foam::thermalDEMCloud::fillRegion(const dictionary& fd, scalar r) const
{
    // Random sequential addition: uniform random centres in the box, kept when they overlap
    // no particle placed before and lie in the mesh. Deterministic for a given seed (its own
    // 64-bit generator, not the library's distributions, so every machine gets the same bed).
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
    // drawn in chunks and tested by every rank at once (the same sequence as in serial).
    const label chunk = Pstream::parRun() ? 4096 : 1;
    List<point> cand;
    boolList inMesh;
    label next = 0;
    while (placed.size() < n && tries++ < maxTries)
    {
        if (Pstream::parRun() && next == cand.size())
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
                inMesh[k] = treeFindCell(cand[k]) >= 0;
            }
            Pstream::listCombineGather(inMesh, orEqOp<bool>());
            Pstream::listCombineScatter(inMesh);
            next = 0;
        }
        const bool par = Pstream::parRun();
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
        if (!free || !inside || (!par && treeFindCell(p) < 0)) continue;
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


// * * * * * * * * * * * * * * Coupling phases  * * * * * * * * * * * * * * //

void Foam::thermalDEMCloud::locate()
{
    clock_.start(phaseClock::locate);
    const auto& P = sys_->particles();
    cell_.resize(P.nOwned, -1);

    label nOutside = 0;
    std::ostringstream first;
    for (std::size_t i = 0; i < P.nOwned; ++i)
    {
        const point x = toVector(P.x[i]);
        label c = cell_[i] >= 0 ? search_->findCell(x, cell_[i]) : -1;
        if (c < 0) c = treeFindCell(x);       // lost the walk: tree search
        cell_[i] = c;
        if (c < 0)
        {
            if (nOutside < 5) first << " " << P.gid[i];
            ++nOutside;
        }
    }
    clock_.stop();

    // collective: every rank writes its state and stops together (a rank stopping alone
    // would leave the others waiting in the next exchange)
    const label nOutsideAll = returnReduce(nOutside, sumOp<label>());
    if (nOutsideAll)
    {
        const word written = writeBeforeStop();
        FatalErrorInFunction
            << nOutsideAll << " particles are outside the mesh at t = "
            << mesh_.time().timeName() << " (first ids:" << first.str().c_str()
            << (Pstream::parRun() ? " on this rank" : "") << ")." << nl << "    " << written
            << nl << exit(FatalError);
    }
}


void Foam::thermalDEMCloud::voidFraction()
{
    clock_.start(phaseClock::voidFraction);
    using namespace thermalDEM::exchange;
    const auto& P = sys_->particles();
    const std::size_t n = P.nOwned;
    const std::size_t nAll = P.size();          // the owned, then the ghosts

    std::vector<thermalDEM::exchange::Vector> centres(nAll);
    for (std::size_t i = 0; i < nAll; ++i) centres[i] = toArray(P.x[i]);
    const SphereSet spheres(centres.data(), P.radius.data(), nAll);

    // The mapping asks for each particle's centre first (then, for divided, its 28 other
    // points): answer owned centres from the walk just done, other points by walking from
    // there. A ghost's centre is in its owner's cells, not here: its points are searched in
    // the tree until one is found here, then walked from.
    std::size_t next = 0;
    label seed = -1;
    CellLocator locator = [&](const thermalDEM::exchange::Vector& q) -> long
    {
        if (next < nAll && q == centres[next])
        {
            seed = next < n ? cell_[next] : -1;
            ++next;
            if (seed >= 0) return seed;
        }
        const point x(q[0], q[1], q[2]);
        const label c = seed >= 0 ? search_->findCell(x, seed) : treeFindCell(x);
        if (seed < 0 && next > n) seed = c;
        return c;
    };
    map_ = mapping_(spheres, locator);

    // Across ranks, each particle's points are found by its owner and its ghosts' holders:
    // renormalise every rank's weights by the particle's count of inside points over all.
    if (!domains_.empty())
    {
        std::vector<double> count(map_.inside.begin(), map_.inside.end());
        sumFromGhosts(count, 1);
        copyToGhosts(count, 1);
        for (std::size_t i = 0; i < nAll; ++i)
        {
            if (count[i] <= map_.inside[i]) continue;
            const double f = map_.inside[i]/count[i];
            for (std::size_t k = map_.offset[i]; k < map_.offset[i + 1]; ++k) map_.weight[k] *= f;
        }
    }

    const scalarField& V = mesh_.V();
    const std::vector<double> cellV(V.begin(), V.end());
    const std::vector<double> a = cellVoidFraction(map_, spheres, cellV);

    scalar aMin = 1;
    label cMin = -1;
    forAll(alpha_, c)
    {
        alpha_[c] = a[c];
        if (a[c] < aMin) { aMin = a[c]; cMin = c; }
    }
    alpha_.correctBoundaryConditions();

    // Each particle's own void fraction: the seed's REV, or its cells' alpha
    eps_.assign(n, 1);
    if (revVoidFraction_)
    {
        // over the owned particles and the ghosts (within the REV of owned ones)
        eps_ = revVoidFraction(spheres, REVSettings{revRadius_});
        eps_.resize(n);
    }
    else
    {
        eps_ = atParticles(alpha_);
        for (std::size_t i = 0; i < n; ++i)
        {
            if (map_.offset[i + 1] == map_.offset[i]) eps_[i] = 1;     // no cell: outside
        }
    }
    for (double& e : eps_) e = std::max(e, double(alphaMin_));
    clock_.stop();

    if (returnReduce(aMin, minOp<scalar>()) < alphaMin_)        // collective, as in locate()
    {
        const word written = writeBeforeStop();
        FatalErrorInFunction
            << "fluid fraction " << returnReduce(aMin, minOp<scalar>()) << " (on this rank "
            << aMin << " in cell " << cMin << " at "
            << (cMin >= 0 ? mesh_.C()[cMin] : point::zero) << ") is below alphaMin " << alphaMin_
            << " (constant/thermalDEMProperties) at t = " << mesh_.time().timeName() << nl
            << "    Use larger cells or cellVoidFraction divided. " << written << nl
            << exit(FatalError);
    }
}


template<class Type>
std::vector<Type> Foam::thermalDEMCloud::atParticles
(
    const GeometricField<Type, fvPatchField, volMesh>& f
) const
{
    // sum of weight x cell value over each particle's cells on this rank, owned and ghosts;
    // the ghosts' sums are added to their owners'
    constexpr int w = pTraits<Type>::nComponents;
    const std::size_t nAll = map_.offset.size() - 1;
    std::vector<double> v(w*nAll, 0.0);
    for (std::size_t i = 0; i < nAll; ++i)
    {
        Type s = Zero;
        for (std::size_t k = map_.offset[i]; k < map_.offset[i + 1]; ++k)
        {
            s += map_.weight[k]*f[map_.cell[k]];
        }
        for (int c = 0; c < w; ++c) v[w*i + c] = component(s, c);
    }
    sumFromGhosts(v, w);

    const std::size_t n = sys_->particles().nOwned;
    std::vector<Type> r(n, Zero);
    for (std::size_t i = 0; i < n; ++i)
    {
        for (int c = 0; c < w; ++c) setComponent(r[i], c) = v[w*i + c];
    }
    return r;
}


void Foam::thermalDEMCloud::exchangeCoefficients(scalar dt)
{
    clock_.start(phaseClock::exchange);
    using namespace thermalDEM::exchange;
    auto& P = sys_->particles();
    const std::size_t n = P.nOwned;
    G_.assign(n, 0);
    Re_.assign(n, 0);
    h_.assign(n, 0);

    const scalar Pr = fluid_.kappa > 0 ? fluid_.rho*fluid_.nu*fluid_.Cp/fluid_.kappa : 1;
    const std::vector<vector> Uf = atParticles(U_);
    for (std::size_t i = 0; i < n; ++i)
    {
        const double d = 2*P.radius[i];
        const double slip = mag(Uf[i] - toVector(P.v[i]));
        const DragInput in{d, eps_[i], slip, fluid_.rho, fluid_.nu};
        P.beta[i] = drag_(in, dragCoeffs_);
        Re_[i] = particleReynolds(in);
        P.hS[i] = 0;        // convection is exchanged through qExt, see evolve()

        if (T_)
        {
            const double Nu = nusselt_(Re_[i], Pr, eps_[i]);
            h_[i] = heatTransferCoefficient(Nu, fluid_.kappa, d);
            const double hS = h_[i]*M_PI*d*d;
            // exponential-integrator conductance over the CFD step (see the header)
            const double mc = 1/P.invHeatCapacity[i];
            const double x = hS*dt/mc;
            G_[i] = x > 1e-8 ? mc*(-std::expm1(-x))/dt : hS;
        }
    }
    clock_.stop();

    // Cell fields for the fluid equations, from the owned particles and the ghosts (their
    // owners' beta, G and T)
    clock_.start(phaseClock::deposit);
    const std::size_t nAll = map_.offset.size() - 1;
    std::vector<double> c3(3*nAll, 0.0);
    for (std::size_t i = 0; i < n; ++i)
    {
        c3[3*i] = P.beta[i];
        c3[3*i + 1] = G_[i];
        c3[3*i + 2] = P.T[i];
    }
    copyToGhosts(c3, 3);
    const scalarField& V = mesh_.V();
    Kd_.primitiveFieldRef() = Zero;
    KT_.primitiveFieldRef() = Zero;
    KTTp_.primitiveFieldRef() = Zero;
    for (std::size_t i = 0; i < nAll; ++i)
    {
        for (std::size_t k = map_.offset[i]; k < map_.offset[i + 1]; ++k)
        {
            const label c = map_.cell[k];
            const scalar w = map_.weight[k]/V[c];
            Kd_[c] += w*c3[3*i];
            KT_[c] += w*c3[3*i + 1];
            KTTp_[c] += w*c3[3*i + 1]*c3[3*i + 2];
        }
    }
    // Explicit drag: the impulses of the last DEM sub-steps, with Kd U^n as the counterpart
    // of the implicit -Kd U the fluid equation carries (their difference vanishes at
    // steady state). Fd holds -sum w J/(dt V) since depositImpulses().
    Fd_.primitiveFieldRef() += Kd_.primitiveField()*U_.oldTime().primitiveField();
    Kd_.correctBoundaryConditions();
    Fd_.correctBoundaryConditions();
    KT_.correctBoundaryConditions();
    KTTp_.correctBoundaryConditions();
    clock_.stop();
}


void Foam::thermalDEMCloud::prepare(scalar dt)
{
    if (!active_) return;
    // keep the fluid fraction of the last step as the old time of this one (d(alpha)/dt)
    alpha_.oldTime();
    locate();
    voidFraction();
    exchangeCoefficients(dt);
}


void Foam::thermalDEMCloud::evolve(scalar dt)
{
    if (!active_) return;

    checkSubSteps(dt);

    clock_.start(phaseClock::interpolate);
    auto& P = sys_->particles();
    const std::size_t n = P.nOwned;
    const volVectorField gradp(fvc::grad(p_));
    const std::vector<vector> Uf = atParticles(U_);
    const std::vector<vector> gradpf = atParticles(gradp);
    const std::vector<scalar> Tf = T_ ? atParticles(*T_) : std::vector<scalar>(n, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        P.uFluid[i] = toVec3(Uf[i]);
        // pressure-gradient force with the hydrostatic part: p is kinematic and excludes
        // the hydrostatic head, so the full gradient is rho (grad p + g) (buoyancy)
        const vector gradP = fluid_.rho*(gradpf[i] + g_);
        const auto F = thermalDEM::exchange::pressureGradientForce
        (
            2*P.radius[i], {gradP.x(), gradP.y(), gradP.z()}
        );
        P.fExt[i] = {F[0], F[1], F[2]};
        // heat: what the fluid's implicit sink took, KT T - KTTp, particle by particle
        P.qExt[i] = T_ ? G_[i]*(Tf[i] - P.T[i]) : 0;
        heatToParticles_ += P.qExt[i]*dt;
    }
    clock_.stop();

    clock_.start(phaseClock::DEM);
    sys_->resetExchange();
    if (!frozen_)
    {
        sys_->run(nSubSteps_);
    }
    else
    {
        // held particles: the drag they resist with over the step; convective heat only
        for (std::size_t i = 0; i < n; ++i)
        {
            P.fluidImpulse[i] = (P.beta[i]*dt)*(P.uFluid[i] - P.v[i]);
            P.T[i] += P.qExt[i]*dt*P.invHeatCapacity[i];
        }
    }
    clock_.stop();

    // Mechanism budget: the heat each mechanism moved in this step (see heatBudget())
    {
        const auto E = sys_->energy();
        double conv = 0;
        for (std::size_t i = 0; i < n; ++i) conv += std::abs(P.qExt[i]);
        budgetConvection_ += conv*dt;
        budgetWall_ += std::abs(E.wallHeat - wallHeatLast_);
        budgetConduction_ = E.conducted;
        wallHeatLast_ = E.wallHeat;
    }

    depositImpulses(dt);
    lastStepDeltaT_ = dt;
    if (Pstream::parRun() && !frozen_)
    {
        clock_.start(phaseClock::DEM);
        migrate();
        exchangeGhosts();
        clock_.stop();
    }
    warnRadiation();
}


void Foam::thermalDEMCloud::checkSubSteps(scalar dt)
{
    const scalar ratio = dt/demDeltaT_;
    nSubSteps_ = label(std::round(ratio));
    if (nSubSteps_ < 1 || mag(ratio - nSubSteps_) > 1e-6*ratio)
    {
        const word written = writeBeforeStop();
        FatalIOErrorInFunction(dict_())
            << "the CFD deltaT " << dt << " is not a whole multiple of demDeltaT "
            << demDeltaT_ << " (ratio " << ratio << ")" << nl
            << "    Set system/controlDict deltaT to n*demDeltaT, with adjustTimeStep no. "
            << written << nl << exit(FatalIOError);
    }
}


Foam::thermalDEMCloud::heatBudget Foam::thermalDEMCloud::budget() const
{
    heatBudget b;
    b.convection = returnReduce(budgetConvection_, sumOp<scalar>());
    b.conduction = returnReduce(budgetConduction_, sumOp<scalar>());
    b.wallConduction = returnReduce(budgetWall_, sumOp<scalar>());
    b.conductionOn = active_ && sys_->settings().conduction;
    return b;
}


void Foam::thermalDEMCloud::warnRadiation()
{
    // Radiation is not modelled; the seed neglects it below 400 C. Say so once.
    if (radiationWarned_) return;
    const auto& P = sys_->particles();
    scalar Tmax = T_ ? gMax(T_->primitiveField()) : -GREAT;
    for (std::size_t i = 0; i < P.nOwned; ++i) Tmax = max(Tmax, P.T[i]);
    Tmax = returnReduce(Tmax, maxOp<scalar>());
    if (Tmax > 673.15)
    {
        radiationWarned_ = true;
        WarningInFunction
            << "temperature " << Tmax << " K exceeds 673.15 K (400 C) at t = "
            << mesh_.time().timeName() << ": radiation, which thermalDEMFoam does not model,"
            << " is no longer negligible (the seed neglects it below 400 C)" << endl;
    }
}


Foam::word Foam::thermalDEMCloud::writeBeforeStop() const
{
    // Nothing is lost: a run stopping after it has advanced writes its current state
    // (fields and particles); at the start time there is nothing new to write.
    Time& runTime = const_cast<Time&>(mesh_.time());
    if (runTime.timeIndex() > startTimeIndex_)
    {
        Info<< "thermalDEM: stopping; writing time " << runTime.timeName() << nl;
        writeParticles();
        runTime.writeNow();
        return "The state at t = " + runTime.timeName() + " was written.";
    }
    return "Nothing was written (the run had not advanced).";
}


void Foam::thermalDEMCloud::depositImpulses(scalar dt)
{
    clock_.start(phaseClock::deposit);
    const auto& P = sys_->particles();
    const scalarField& V = mesh_.V();
    Fd_.primitiveFieldRef() = Zero;
    // the owned particles' impulses, and the ghosts' from their owners
    const std::size_t nAll = map_.offset.size() - 1;
    std::vector<double> J(3*nAll, 0.0);
    for (std::size_t i = 0; i < P.nOwned; ++i)
    {
        J[3*i] = P.fluidImpulse[i].x;
        J[3*i + 1] = P.fluidImpulse[i].y;
        J[3*i + 2] = P.fluidImpulse[i].z;
    }
    copyToGhosts(J, 3);
    for (std::size_t i = 0; i < nAll; ++i)
    {
        const vector Ji(J[3*i], J[3*i + 1], J[3*i + 2]);
        for (std::size_t k = map_.offset[i]; k < map_.offset[i + 1]; ++k)
        {
            const label c = map_.cell[k];
            Fd_[c] -= map_.weight[k]*Ji/(dt*V[c]);
        }
    }
    clock_.stop();
}


Foam::thermalDEMCloud::bedStatistics Foam::thermalDEMCloud::statistics() const
{
    bedStatistics s;
    if (!active_) return s;
    const auto& P = sys_->particles();
    const std::size_t n = P.nOwned;
    s.Tmin = GREAT;
    s.Tmax = -GREAT;
    s.porosity = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        s.Tmean += P.T[i];
        s.Tmin = min(s.Tmin, P.T[i]);
        s.Tmax = max(s.Tmax, P.T[i]);
        s.porosity += eps_.size() == n ? eps_[i] : 1;
        s.h += h_.size() == n ? h_[i] : 0;
        s.Re += Re_.size() == n ? Re_[i] : 0;
        s.storedHeat += P.T[i]/P.invHeatCapacity[i];
    }
    s.wallHeat = sys_->energy().wallHeat;
    // sums over the ranks (each particle is owned by one)
    const label nAll = returnReduce(label(n), sumOp<label>());
    if (Pstream::parRun())
    {
        List<scalar> sums({s.Tmean, s.porosity, s.h, s.Re, s.storedHeat, s.wallHeat});
        Pstream::listCombineGather(sums, plusEqOp<scalar>());
        Pstream::listCombineScatter(sums);
        s.Tmean = sums[0]; s.porosity = sums[1]; s.h = sums[2]; s.Re = sums[3];
        s.storedHeat = sums[4]; s.wallHeat = sums[5];
        reduce(s.Tmin, minOp<scalar>());
        reduce(s.Tmax, maxOp<scalar>());
    }
    if (nAll == 0) return bedStatistics();
    s.Tmean /= nAll;
    s.porosity /= nAll;
    s.h /= nAll;
    s.Re /= nAll;
    return s;
}


// * * * * * * * * * * * * * * * * * Output  * * * * * * * * * * * * * * * * //

void Foam::thermalDEMCloud::writeParticles() const
{
    // OpenFOAM's own lagrangian format: <time>/lagrangian/<cloudName>/positions (and
    // coordinates) through a passiveParticleCloud, plus one IOField per property, so that
    // ParaView's reader, foamToVTK, decomposePar and reconstructPar need nothing extra.
    if (!active_) return;
    const auto& P = sys_->particles();
    const std::size_t n = P.nOwned;

    // Particles in the mesh; one outside it (the run is stopping because of it, and the
    // log names it) has no cell and is left out of every field alike.
    std::vector<std::size_t> kept;
    kept.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (cell_.size() > i && cell_[i] >= 0) kept.push_back(i);
    }
    if (kept.size() < n)
    {
        WarningInFunction
            << label(n - kept.size()) << " particles outside the mesh are not written" << endl;
    }

    passiveParticleCloud c(mesh_, cloudName_, IDLList<passiveParticle>());
    for (std::size_t i : kept)
    {
        c.addParticle(new passiveParticle(mesh_, toVector(P.x[i]), cell_[i]));
    }
    auto io = [&](const word& name)
    {
        return IOobject(name, mesh_.time().timeName(), c, IOobject::NO_READ, IOobject::NO_WRITE);
    };
    const label np = label(kept.size());
    vectorIOField U(io("U"), np), omega(io("omega"), np);
    scalarIOField d(io("d"), np), T(io("T"), np);
    labelIOField id(io("id"), np);
    // restart state: exact positions, the last step's force, torque and heat rate (velocity
    // Verlet starts from them) and the contact histories
    vectorIOField x(io("position"), np), f(io("f"), np), torque(io("torque"), np);
    scalarIOField Q(io("Q"), np);
    for (label k = 0; k < np; ++k)
    {
        const std::size_t i = kept[k];
        U[k] = toVector(P.v[i]);
        omega[k] = toVector(P.omega[i]);
        d[k] = 2*P.radius[i];
        T[k] = P.T[i];
        id[k] = label(P.gid[i]);
        x[k] = toVector(P.x[i]);
        f[k] = toVector(P.f[i]);
        torque[k] = toVector(P.torque[i]);
        Q[k] = P.Q[i];
    }
    c.write();
    for (const regIOobject* o :
         {static_cast<regIOobject*>(&U), static_cast<regIOobject*>(&omega),
          static_cast<regIOobject*>(&d), static_cast<regIOobject*>(&T),
          static_cast<regIOobject*>(&id), static_cast<regIOobject*>(&x),
          static_cast<regIOobject*>(&f), static_cast<regIOobject*>(&torque),
          static_cast<regIOobject*>(&Q)})
    {
        o->write();
    }
    writeContactHistory(c.objectPath()/"contactHistory");
}


void Foam::thermalDEMCloud::writeContactHistory(const fileName& file) const
{
    // One touching contact a line; the class name keeps decomposePar and ParaView off it.
    const auto records = sys_->contactHistory();
    mkDir(file.path());
    OFstream os(file);
    os.precision(17);
    os  << "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
        << "    class thermalDEMContactHistory;\n    object contactHistory;\n}\n"
        << "// gid kind(0 pair, 1 plane, 2 triangle) other tri shear(3) roll(3) vn0\n"
        << "records " << label(records.size()) << nl;
    for (const auto& r : records)
    {
        os  << label(r.gid) << ' ' << r.kind << ' ' << label(r.other) << ' ' << r.tri << ' '
            << r.state.shear.x << ' ' << r.state.shear.y << ' ' << r.state.shear.z << ' '
            << r.state.roll.x << ' ' << r.state.roll.y << ' ' << r.state.roll.z << ' '
            << r.state.vn0 << nl;
    }
}


std::vector<thermalDEM::System::ContactRecord>
Foam::thermalDEMCloud::readContactHistory(const fileName& file)
{
    std::vector<thermalDEM::System::ContactRecord> records;
    std::ifstream is(file);
    std::string word;
    while (is >> word && word != "records") {}
    long n = 0;
    is >> n;
    for (long k = 0; k < n && is; ++k)
    {
        thermalDEM::System::ContactRecord r;
        is  >> r.gid >> r.kind >> r.other >> r.tri
            >> r.state.shear.x >> r.state.shear.y >> r.state.shear.z
            >> r.state.roll.x >> r.state.roll.y >> r.state.roll.z >> r.state.vn0;
        records.push_back(r);
    }
    if (!is || long(records.size()) != n)
    {
        FatalErrorInFunction
            << "cannot read " << n << " contact records from " << file << nl
            << exit(FatalError);
    }
    return records;
}


void Foam::thermalDEMCloud::restoreRestartState()
{
    if (!restart_.valid()) return;
    auto& P = sys_->particles();
    for (std::size_t i = 0; i < P.nOwned; ++i)
    {
        P.f[i] = toVec3(restart_->f[i]);
        P.torque[i] = toVec3(restart_->torque[i]);
        P.Q[i] = restart_->Q[i];
    }
    const std::size_t k = sys_->restoreContactHistory(restart_->history);
    Info<< "thermalDEM: restored forces, heat rates and " << label(k) << " of "
        << label(restart_->history.size()) << " contact histories" << nl;
    restart_.clear();
}


// ************************************************************************* //
