#include "cloudIO.H"
#include "vectorConversion.H"

#include "IOField.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "writeFailure.H"
#include "labelIOField.H"
#include "passiveParticleCloud.H"
#include "scalarIOField.H"
#include "vectorIOField.H"

#include <fstream>

void Foam::cloudIO::writeParticles
(
    const fvMesh& mesh,
    const word& cloudName,
    const thermalDEM::System& sys,
    const std::vector<long>& cell
)
{
    const auto& P = sys.view();
    const std::size_t n = P.nOwned;

    // Particles in the mesh; one outside it (the run is stopping because of it, and the
    // log names it) has no cell and is left out of every field alike.
    std::vector<std::size_t> kept;
    kept.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (cell.size() > i && cell[i] >= 0) kept.push_back(i);
    }
    if (kept.size() < n)
    {
        WarningInFunction
            << label(n - kept.size()) << " particles outside the mesh are not written" << endl;
    }

    passiveParticleCloud c(mesh, cloudName, IDLList<passiveParticle>());
    for (std::size_t i : kept)
    {
        c.addParticle(new passiveParticle(mesh, toVector(P.x[i]), cell[i]));
    }
    auto io = [&](const word& name)
    {
        return IOobject(name, mesh.time().timeName(), c, IOobject::NO_READ, IOobject::NO_WRITE);
    };
    const label np = label(kept.size());
    vectorIOField U(io("U"), np), omega(io("omega"), np);
    scalarIOField d(io("d"), np), T(io("T"), np);
    labelIOField id(io("id"), np);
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
    const Time& time = mesh.time();
    writeOrStop(time, c.objectPath(), [&]() { return c.write(); });
    for (const regIOobject* o :
         {static_cast<regIOobject*>(&U), static_cast<regIOobject*>(&omega),
          static_cast<regIOobject*>(&d), static_cast<regIOobject*>(&T),
          static_cast<regIOobject*>(&id), static_cast<regIOobject*>(&x),
          static_cast<regIOobject*>(&f), static_cast<regIOobject*>(&torque),
          static_cast<regIOobject*>(&Q)})
    {
        writeOrStop(time, o->objectPath(), [&]() { return o->write(); });
    }
    const fileName history = c.objectPath()/"contactHistory";
    writeOrStop(time, history, [&]() { return writeContactHistory(history, sys); });

    // the marker last, on every rank (decomposePar and reconstructPar copy uniform/)
    IOdictionary marker
    (
        IOobject
        (
            cloudName, mesh.time().timeName(), "uniform", mesh,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        )
    );
    marker.add("nParticles", returnReduce(np, sumOp<label>()));
    writeOrStop(time, marker.objectPath(), [&]() { return marker.regIOobject::write(); });
}


Foam::label Foam::cloudIO::writtenParticles(const fvMesh& mesh, const word& cloudName)
{
    IOobject io
    (
        cloudName, mesh.time().timeName(), "uniform", mesh,
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    label n = -1;
    if (io.typeHeaderOk<IOdictionary>(true))
    {
        n = IOdictionary(io).get<label>("nParticles");
    }
    return returnReduce(n, maxOp<label>());
}


Foam::autoPtr<Foam::cloudIO::restartState> Foam::cloudIO::readRestartState
(
    const objectRegistry& c,
    const fileName& cloudDir,
    const word& cloudName
)
{
    const Time& time = c.time();
    auto read = [&](const word& name)
    {
        return IOobject(name, time.timeName(), c, IOobject::MUST_READ, IOobject::NO_WRITE);
    };
    autoPtr<restartState> s(new restartState);
    s->f = vectorIOField(read("f"));
    s->torque = vectorIOField(read("torque"));
    s->Q = scalarIOField(read("Q"));
    // decomposePar does not split contactHistory: read the undecomposed case's (records of
    // particles not owned here are ignored by the restore); on one rank the two are one
    const fileName local = cloudDir/"contactHistory";
    const fileName global =
        time.globalPath()/time.timeName()/cloud::prefix/cloudName/"contactHistory";
    if (isFile(local)) s->history = readContactHistory(local);
    else if (isFile(global)) s->history = readContactHistory(global);
    else
    {
        FatalErrorInFunction
            << "restart from " << cloudDir << ": contactHistory is missing (here and in "
            << global.path() << "), but the cloud was written with its restart state" << nl
            << "    Without it the contacts restart without their tangential history:"
            << " restore it, or restart from an earlier time" << nl << exit(FatalError);
    }
    return s;
}


void Foam::cloudIO::restore(const restartState& state, thermalDEM::System& sys)
{
    const std::size_t n = sys.view().nOwned;
    std::vector<thermalDEM::Vec3> f(n), torque(n);
    std::vector<double> Q(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        f[i] = toVec3(state.f[i]);
        torque[i] = toVec3(state.torque[i]);
        Q[i] = state.Q[i];
    }
    sys.restoreLastForces(f, torque, Q);
    const std::size_t k = sys.restoreContactHistory(state.history);
    Info<< "thermalDEM: restored forces, heat rates and " << label(k) << " of "
        << label(state.history.size()) << " contact histories" << nl;
}


bool Foam::cloudIO::writeContactHistory(const fileName& file, const thermalDEM::System& sys)
{
    // One touching contact a line; the class name keeps decomposePar and ParaView off it.
    const auto records = sys.contactHistory();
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
    os.flush();
    return os.good();
}


std::vector<thermalDEM::System::ContactRecord>
Foam::cloudIO::readContactHistory(const fileName& file)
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
