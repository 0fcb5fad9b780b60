#include "migration.H"
#include "particleRecord.H"
#include "vectorConversion.H"

#include "PstreamBuffers.H"

#include <unordered_map>

using namespace Foam::particleRecord;

Foam::migration::migration
(
    const fvMesh& mesh,
    thermalDEM::System& sys,
    halo& h,
    const particleLocator& locator,
    phaseClock& clock
)
:
    mesh_(mesh),
    sys_(sys),
    halo_(h),
    locator_(locator),
    clock_(clock),
    decomposed_(Pstream::parRun())
{}


void Foam::migration::setUp()
{
    if (!decomposed_) return;
    nGlobal_ = returnReduce(label(sys_.view().nOwned), sumOp<label>());
}


std::vector<std::size_t> Foam::migration::relocate(particleCouplingValues& values)
{
    // Where the owned particles are now; the motion budget of the ghost layer
    const auto& P = sys_.view();
    const std::size_t n = P.nOwned;
    const auto& xExchanged = halo_.exchangedCentres();
    values.cell.resize(n, -1);
    std::vector<std::size_t> leaving;
    scalar moved2 = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const label c = locator_.relocate(toVector(P.x[i]), values.cell[i]);
        values.cell[i] = c;
        if (c < 0) leaving.push_back(i);
        if (i < xExchanged.size()) moved2 = max(moved2, thermalDEM::norm2(P.x[i] - xExchanged[i]));
    }
    const scalar moved = returnReduce(std::sqrt(moved2), maxOp<scalar>());
    if (moved > halo_.motionBudget() && motionWarnings_++ < 5)
    {
        WarningInFunction
            << "a particle moved " << moved << " m over the CFD step, more than the ghost"
            << " layer's motion budget " << halo_.motionBudget() << " m (halo "
            << halo_.width() << " m): contacts across processor boundaries may have been"
            << " missed" << endl;
    }
    return leaving;
}


void Foam::migration::run(particleCouplingValues& values, runStop& stop)
{
    if (!decomposed_) return;
    const phaseClock::communicationTimer timer(clock_);
    const std::size_t n = sys_.view().nOwned;
    const auto& domains = halo_.domains();
    const std::vector<std::size_t> leaving = relocate(values);

    // The leaving particles' records (state and the history of their contacts); they stay
    // here as ghosts until the ghost exchange that follows, so that their pairs with the
    // particles staying keep their history through the list builds until then.
    std::vector<particleCouplingValues::one> leavingValues;
    for (std::size_t i : leaving) leavingValues.push_back(values.at(i));
    std::vector<thermalDEM::ParticleRecord> records;
    if (!leaving.empty())
    {
        values.remove(leaving, n);
        records = sys_.removeOwned(leaving, true);
    }

    PstreamBuffers pb(Pstream::commsTypes::nonBlocking);
    std::vector<packer> out(domains.size());
    label nUnsent = 0;
    for (std::size_t k = 0; k < records.size(); ++k)
    {
        packer rec;
        putMigrant(rec, records[k], leavingValues[k]);
        // to every neighbour whose mesh box holds it; the one whose cells hold it keeps it
        const point x = toVector(records[k].init.x);
        bool sent = false;
        for (std::size_t d = 0; d < domains.size(); ++d)
        {
            if (!expanded(domains[d].box, 1e-6*halo_.width()).contains(x)) continue;
            appendMigrant(out[d], rec);
            sent = true;
        }
        if (!sent) ++nUnsent;
    }
    for (std::size_t k = 0; k < domains.size(); ++k)
    {
        UOPstream os(domains[k].proc, pb);
        os << List<scalar>(std::move(out[k].buf));
    }
    pb.finishedSends();

    std::vector<migrant> arrivals;
    for (const halo::neighbourDomain& d : domains)
    {
        UIPstream is(d.proc, pb);
        List<scalar> buf(is);
        unpacker u{buf};
        while (u.more())
        {
            migrant a = getMigrant(u);
            a.values.cell = locator_.treeFindCell(toVector(a.r.init.x));
            if (a.values.cell >= 0) arrivals.push_back(std::move(a));
        }
    }

    // Arrivals: their ghost copy here (if any) is replaced by the owned particle, with its
    // history (the lists built once, history carried by gid, then restored)
    std::vector<thermalDEM::ParticleRecord> arrived;
    for (const migrant& a : arrivals)
    {
        arrived.push_back(a.r);
        values.append(a.values);
    }
    if (!arrived.empty()) sys_.insertOwned(arrived);

    const label nNow = returnReduce(label(sys_.view().nOwned), sumOp<label>());
    if (nNow != nGlobal_)
    {
        const label nLost = nGlobal_ - nNow;
        const label nFar = returnReduce(nUnsent, sumOp<label>());
        const word t = mesh_.time().timeName();
        stop.request(FUNCTION_NAME, [=](Ostream& os)
        {
            os  << nLost << " particles left the mesh (or were found by two ranks) at t = "
                << t << " (" << nFar << " were near no processor patch). ";
        });
        return;
    }
    const label nArrived = returnReduce(label(arrivals.size()), sumOp<label>());
    nMigrated_ += nArrived;
    if (nArrived)
    {
        Info<< "thermalDEM: " << nArrived << " particles changed rank (" << nMigrated_
            << " since the start)" << nl;
    }
}
