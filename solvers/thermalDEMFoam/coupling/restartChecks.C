#include "restartChecks.H"

#include "cloud.H"
#include "volFields.H"

// The ranks together read the number of particles the marker counts (when there is one)
void Foam::restartChecks::requireAllRead
(
    const fvMesh& mesh, const word& cloudName, label nLocal, label nWritten
)
{
    labelList perRank(Pstream::nProcs(), 0);
    perRank[Pstream::myProcNo()] = nLocal;
    Pstream::gatherList(perRank);
    Pstream::scatterList(perRank);
    const label nRead = sum(perRank);
    if (nWritten >= 0 && nRead != nWritten)
    {
        FatalErrorInFunction
            << "restart at t = " << mesh.time().timeName() << ": the cloud " << cloudName
            << " was written with " << nWritten << " particles but " << nRead
            << " were read (per rank: " << perRank << ")" << nl
            << "    " << mesh.time().timeName()/cloud::prefix/cloudName
            << " is missing or incomplete on a rank: restore it, or restart from an"
            << " earlier time; the particles are not re-created from constant/" << nl
            << exit(FatalError);
    }
}


// A start time later than the case's first time is a restart: its particles come from the
// cloud written there, never silently re-created from constant/
void Foam::restartChecks::refuseFreshStartAfterFirstTime
(
    const fvMesh& mesh, const word& cloudName
)
{
    const instantList times = mesh.time().times();
    const bool later = times.size() && mesh.time().value() > times.first().value();
    if (returnReduce(later, orOp<bool>()))
    {
        FatalErrorInFunction
            << "restart at t = " << mesh.time().timeName() << " has no cloud: "
            << mesh.time().timeName()/cloud::prefix/cloudName << " is missing on every rank"
            << nl << "    The particles are not re-created from constant/ at a later time:"
            << " restore the cloud, restart from a time that has one, or start afresh"
            << " from t = " << times.first().name() << nl << exit(FatalError);
    }
}


// A cloud at a restart time without the marker written last: its write did not finish
// (a run killed while writing), and some of its files may be missing or cut short
void Foam::restartChecks::refuseUnfinishedWrite
(
    const fvMesh& mesh, const word& cloudName
)
{
    const instantList times = mesh.time().times();
    label k = times.size() - 1;
    while (k > 0 && times[k].value() >= mesh.time().value()) --k;
    const bool later = times.size() && mesh.time().value() > times.first().value();
    if (returnReduce(later, orOp<bool>()))
    {
        FatalErrorInFunction
            << "restart at t = " << mesh.time().timeName() << ": the cloud "
            << mesh.time().timeName()/cloud::prefix/cloudName << " has no "
            << mesh.time().timeName()/"uniform"/cloudName << ", which is written last:"
            << " its write did not finish (the run was killed while writing?)" << nl
            << "    Restart from the time before (" << times[k].name()
            << ": startFrom startTime; startTime " << times[k].name() << ";) or remove "
            << mesh.time().timeName() << nl << exit(FatalError);
    }
}


// Particles created from constant/ at the start time: a fluid fraction or drag source found
// there (left by another run, or copied with the fields) would be read as restart state of
// particles that do not exist
void Foam::restartChecks::refuseCouplingFields(const fvMesh& mesh)
{
    for (const word name : {"alpha", "dragSource"})
    {
        IOobject io(name, mesh.time().timeName(), mesh, IOobject::MUST_READ);
        const std::string f = mesh.time().timeName() + "/" + name;
        if (returnReduce(io.typeHeaderOk<volScalarField>(false), orOp<bool>()))
        {
            FatalErrorInFunction
                << f.c_str() << " is present, but there is no cloud at t = "
                << mesh.time().timeName() << ": the particles are created from"
                << " constant/thermalDEMProperties, and " << name << " is computed from them"
                << nl << "    Remove " << f.c_str() << " (a leftover of another run?)" << nl
                << exit(FatalError);
        }
    }
}


void Foam::restartChecks::warnInexactRestart(const fvMesh& mesh)
{
    const Time& time = mesh.time();
    const unsigned digits = IOstream::defaultPrecision();
    if (time.writeFormat() == IOstream::ASCII && digits < 17)
    {
        WarningInFunction
            << "restart at t = " << time.timeName() << " from ASCII output at writePrecision "
            << label(digits) << ": the state read is rounded, so the run does not continue"
            << " bit for bit" << nl
            << "    For exact restarts write with writePrecision 17 or writeFormat binary"
            << " (system/controlDict)" << endl;
    }
}


// A field written by every rank at the same time: missing on some (deleted, a write cut
// short) is not a fresh start on those ranks
void Foam::restartChecks::requireOnEveryRank(const IOobject& io, bool here)
{
    boolList perRank(Pstream::nProcs(), false);
    perRank[Pstream::myProcNo()] = here;
    Pstream::gatherList(perRank);
    Pstream::scatterList(perRank);
    labelList missing;
    forAll(perRank, rank)
    {
        if (!perRank[rank]) missing.append(rank);
    }
    if (missing.size() && missing.size() < perRank.size())
    {
        FatalErrorInFunction
            << "restart at t = " << io.time().timeName() << ": " << io.name()
            << " is missing on rank(s) " << missing << " but present on the others" << nl
            << "    (processor<rank>/" << io.time().timeName() << "/" << io.name()
            << " deleted, or a write cut short?) Restore it, or restart from an earlier time"
            << nl << exit(FatalError);
    }
}


// The fluid fraction of a restart: in (0, 1] in every cell (a field from another case, or
// edited by hand, is not the fraction the last step used)
void Foam::restartChecks::requireFluidFraction(const volScalarField& alpha)
{
    const scalarField& a = alpha.primitiveField();
    label bad = -1;
    forAll(a, celli)
    {
        if (!(a[celli] > 0 && a[celli] <= 1)) { bad = celli; break; }
    }
    if (returnReduce(bad >= 0, orOp<bool>()))
    {
        OSstream& os = FatalErrorInFunction;
        os  << "restart: " << alpha.objectPath().c_str() << " holds alpha ";
        if (bad >= 0) os << a[bad] << " in cell " << bad;
        else os << "outside (0, 1] on another rank";
        os  << ", not valid; expected a fluid fraction in (0, 1]" << nl
            << "    (the field the last step wrote; restore it, or restart from an earlier"
            << " time)" << nl << exit(FatalError);
    }
}
