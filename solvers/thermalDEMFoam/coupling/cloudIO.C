#include "cloudIO.H"
#include "restartChecks.H"
#include "vectorConversion.H"

#include "IOField.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "labelFieldIOField.H"
#include "writeFailure.H"
#include "labelIOField.H"
#include "passiveParticleCloud.H"
#include "scalarFieldIOField.H"
#include "scalarIOField.H"
#include "vectorFieldIOField.H"
#include "vectorIOField.H"

#include <fstream>
#include <unordered_map>

namespace
{

// Written with 17 significant digits whatever writePrecision: a restart continues the
// tangential springs bit for bit.
class fullPrecision
{
    Foam::label old_;
public:
    fullPrecision() : old_(Foam::IOstream::defaultPrecision())
    {
        Foam::IOstream::defaultPrecision(Foam::max(old_, Foam::label(17)));
    }
    ~fullPrecision() { Foam::IOstream::defaultPrecision(old_); }
};

// A list per particle, written in the compact form (offsets, then all entries) with the
// compact class name in every format. OpenFOAM's CompactIOField writes ASCII under the
// IOField<Field<T>> class name, which reconstructPar (v1912) passes over; under the compact
// name decomposePar and reconstructPar both carry the field.
template<class Type>
class compactListField
:
    public Foam::CompactIOField<Foam::Field<Type>, Type>
{
public:
    using Foam::CompactIOField<Foam::Field<Type>, Type>::CompactIOField;

    bool writeObject
    (
        Foam::IOstream::streamFormat fmt,
        Foam::IOstream::versionNumber ver,
        Foam::IOstream::compressionType cmp,
        const bool valid
    ) const override
    {
        return Foam::regIOobject::writeObject(fmt, ver, cmp, valid);
    }

    bool writeData(Foam::Ostream& os) const override
    {
        Foam::labelList start(this->size() + 1, 0);
        forAll(*this, i) start[i + 1] = start[i] + (*this)[i].size();
        Foam::Field<Type> entries(start.last());
        Foam::label k = 0;
        forAll(*this, i)
        {
            for (const Type& v : (*this)[i]) entries[k++] = v;
        }
        os << start << Foam::nl << entries;
        return os.good();
    }
};

} // namespace


void Foam::cloudIO::writeParticles
(
    const fvMesh& mesh,
    const word& cloudName,
    const wordList& kindNames,
    const dictionary& injection,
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
    labelIOField id(io("id"), np), kind(io("kind"), np);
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
        kind[k] = P.kind[i];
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
          static_cast<regIOobject*>(&id), static_cast<regIOobject*>(&kind),
          static_cast<regIOobject*>(&x),
          static_cast<regIOobject*>(&f), static_cast<regIOobject*>(&torque),
          static_cast<regIOobject*>(&Q)})
    {
        writeOrStop(time, o->objectPath(), [&]() { return o->write(); });
    }
    writeContactFields(c, sys, kept);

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
    marker.add("kinds", kindNames);
    // the estimated impact speed is kept over a restart (it sets demDeltaT auto's step)
    marker.add("impactSpeed", sys.stability().impactSpeed);
    if (!injection.empty()) marker.add("injection", injection);
    const fullPrecision digits;     // the injection's carried fraction and deferred centres
    writeOrStop(time, marker.objectPath(), [&]() { return marker.regIOobject::write(); });
}


namespace
{

// This rank's record of the cloud at the start time (<time>/uniform/<cloudName>); found
// false when it has none. Called on every rank: the read may be collective.
Foam::dictionary readMarker(const Foam::fvMesh& mesh, const Foam::word& cloudName, bool& found)
{
    using namespace Foam;
    IOobject io
    (
        cloudName, mesh.time().timeName(), "uniform", mesh,
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    found = io.typeHeaderOk<IOdictionary>(true);
    return found ? dictionary(IOdictionary(io)) : dictionary();
}

} // namespace


Foam::label Foam::cloudIO::writtenParticles(const fvMesh& mesh, const word& cloudName)
{
    bool found = false;
    const dictionary marker = readMarker(mesh, cloudName, found);
    const label n = found ? marker.get<label>("nParticles") : -1;
    return returnReduce(n, maxOp<label>());
}


Foam::wordList Foam::cloudIO::writtenKinds(const fvMesh& mesh, const word& cloudName)
{
    bool found = false;
    const dictionary marker = readMarker(mesh, cloudName, found);
    wordList names;
    marker.readIfPresent("kinds", names);
    Pstream::scatter(names);
    return names;
}


Foam::scalar Foam::cloudIO::writtenImpactSpeed(const fvMesh& mesh, const word& cloudName)
{
    bool found = false;
    const dictionary marker = readMarker(mesh, cloudName, found);
    scalar v = -1;
    marker.readIfPresent("impactSpeed", v);
    return v;       // each rank's own: each assessed its own particles
}


Foam::dictionary Foam::cloudIO::writtenInjection(const fvMesh& mesh, const word& cloudName)
{
    // the master's record, the same on every rank (a rank may lack its uniform folder)
    bool found = false;
    const dictionary marker = readMarker(mesh, cloudName, found);
    string text(" ");       // never empty: an empty string is not sent as one
    if (const dictionary* d = marker.findDict("injection"))
    {
        OStringStream os;
        os.precision(17);
        d->writeEntries(os);
        text += os.str();
    }
    Pstream::scatter(text);
    IStringStream is(text);
    return dictionary(is);
}


Foam::autoPtr<Foam::cloudIO::restartState> Foam::cloudIO::readRestartState
(
    const objectRegistry& c,
    const fileName& cloudDir,
    const word& cloudName,
    const labelUList& ids
)
{
    const Time& time = c.time();
    auto read = [&](const word& name)
    {
        return IOobject(name, time.timeName(), c, IOobject::MUST_READ, IOobject::NO_WRITE);
    };
    const fileName legacy = cloudDir/"contactHistory";
    const fileName legacyGlobal =
        time.globalPath()/time.timeName()/cloud::prefix/cloudName/"contactHistory";
    autoPtr<restartState> s(new restartState);
    s->f = vectorIOField(read("f"));
    s->torque = vectorIOField(read("torque"));
    s->Q = scalarIOField(read("Q"));
    if (isFile(cloudDir/"contactKind"))
    {
        s->history = readContactFields(c, cloudDir, ids);
    }
    else if (isFile(legacy) || isFile(legacyGlobal))
    {
        // written before the contact fields: one file, which decomposePar does not split
        // (records of particles not owned here are ignored by the restore)
        const fileName f = isFile(legacy) ? legacy : legacyGlobal;
        s->history = readContactHistory(f);
        Info<< "thermalDEM: restart reads the contact histories from the older file " << f
            << nl;
    }
    else
    {
        FatalErrorInFunction
            << "restart from " << cloudDir << ": the contact history (contactKind, "
            << "contactOther, contactTri, contactShear, contactRoll, contactVn0) is missing,"
            << " but the cloud was written with its restart state" << nl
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


void Foam::cloudIO::writeContactFields
(
    const objectRegistry& c,
    const thermalDEM::System& sys,
    const std::vector<std::size_t>& kept
)
{
    const auto& P = sys.view();
    std::unordered_map<std::int64_t, label> index;
    for (std::size_t k = 0; k < kept.size(); ++k) index[P.gid[kept[k]]] = label(k);

    const label np = label(kept.size());
    auto io = [&](const word& name)
    {
        return IOobject(name, c.time().timeName(), c, IOobject::NO_READ, IOobject::NO_WRITE);
    };
    compactListField<label> kind(io("contactKind"), np), other(io("contactOther"), np),
        tri(io("contactTri"), np);
    compactListField<vector> shear(io("contactShear"), np), roll(io("contactRoll"), np);
    compactListField<scalar> vn0(io("contactVn0"), np);
    for (const auto& r : sys.contactHistory())
    {
        const auto it = index.find(r.gid);
        if (it == index.end()) continue;        // a particle outside the mesh (not written)
        const label k = it->second;
        kind[k].append(r.kind);
        other[k].append(label(r.other));
        tri[k].append(r.tri);
        shear[k].append(toVector(r.state.shear));
        roll[k].append(toVector(r.state.roll));
        vn0[k].append(r.state.vn0);
    }
    const fullPrecision digits;
    for (const regIOobject* o :
         {static_cast<regIOobject*>(&kind), static_cast<regIOobject*>(&other),
          static_cast<regIOobject*>(&tri), static_cast<regIOobject*>(&shear),
          static_cast<regIOobject*>(&roll), static_cast<regIOobject*>(&vn0)})
    {
        writeOrStop(c.time(), o->objectPath(), [&]() { return o->write(); });
    }
}


std::vector<thermalDEM::System::ContactRecord> Foam::cloudIO::readContactFields
(
    const objectRegistry& c,
    const fileName& cloudDir,
    const labelUList& id
)
{
    auto read = [&](const word& name)
    {
        return IOobject(name, c.time().timeName(), c, IOobject::MUST_READ, IOobject::NO_WRITE);
    };
    const label n = id.size();
    // either class: ours (compact), or reconstructPar's ASCII output (IOField<Field<T>>)
    const labelFieldCompactIOField kind(read("contactKind")), other(read("contactOther")),
        tri(read("contactTri"));
    const vectorFieldCompactIOField shear(read("contactShear")), roll(read("contactRoll"));
    const scalarFieldCompactIOField vn0(read("contactVn0"));
    restartChecks::requireLength(kind, "contactKind", n, cloudDir);
    restartChecks::requireLength(other, "contactOther", n, cloudDir);
    restartChecks::requireLength(tri, "contactTri", n, cloudDir);
    restartChecks::requireLength(shear, "contactShear", n, cloudDir);
    restartChecks::requireLength(roll, "contactRoll", n, cloudDir);
    restartChecks::requireLength(vn0, "contactVn0", n, cloudDir);

    std::vector<thermalDEM::System::ContactRecord> records;
    for (label k = 0; k < n; ++k)
    {
        const label m = kind[k].size();
        if (other[k].size() != m || tri[k].size() != m || shear[k].size() != m
         || roll[k].size() != m || vn0[k].size() != m)
        {
            FatalErrorInFunction
                << "restart from " << cloudDir << ": particle " << id[k] << " (entry " << k
                << ") has " << m << " contacts in contactKind but " << other[k].size() << ", "
                << tri[k].size() << ", " << shear[k].size() << ", " << roll[k].size() << ", "
                << vn0[k].size() << " in contactOther, contactTri, contactShear, contactRoll,"
                << " contactVn0" << nl
                << "    The contact fields are written together: restore them, or restart"
                << " from an earlier time" << nl << exit(FatalError);
        }
        for (label e = 0; e < m; ++e)
        {
            thermalDEM::System::ContactRecord r;
            r.gid = id[k];
            r.kind = int(kind[k][e]);
            r.other = other[k][e];
            r.tri = int(tri[k][e]);
            r.state.shear = toVec3(shear[k][e]);
            r.state.roll = toVec3(roll[k][e]);
            r.state.vn0 = vn0[k][e];
            records.push_back(r);
        }
    }
    return records;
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
