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
    nGlobal_ = returnReduce(label(sys_.particles().nOwned), sumOp<label>());
}


std::vector<std::size_t> Foam::migration::relocate(particleCouplingValues& values)
{
    // Where the owned particles are now; the motion budget of the ghost layer
    const auto& P = sys_.particles();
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
    auto& P = sys_.particles();
    const std::size_t n = P.nOwned;
    const auto& domains = halo_.domains();
    const std::vector<std::size_t> leaving = relocate(values);

    // Records of the leaving particles: state and the history of their contacts
    std::unordered_map<std::int64_t, std::vector<thermalDEM::System::ContactRecord>> wallsOf;
    std::unordered_map<std::size_t, std::vector<thermalDEM::HistoryRecord>> heldOf;
    if (!leaving.empty())
    {
        for (const auto& r : sys_.contactHistory())
        {
            if (r.kind != thermalDEM::System::ContactRecord::pair) wallsOf[r.gid].push_back(r);
        }
        const auto& nl = sys_.neighbours();
        std::vector<char> isLeaving(P.size(), 0);
        for (std::size_t i : leaving) isLeaving[i] = 1;
        for (std::size_t e = 0; e < nl.j.size(); ++e)
        {
            if (!isLeaving[nl.j[e]] || nl.vn0[e] == 0) continue;
            thermalDEM::ContactState s;
            s.shear = nl.shear[e];
            s.vn0 = nl.vn0[e];
            if (!nl.roll.empty()) s.roll = nl.roll[e];
            heldOf[nl.j[e]].push_back({P.gid[nl.owner[e]], s});
        }
    }
    PstreamBuffers pb(Pstream::commsTypes::nonBlocking);
    std::vector<packer> out(domains.size());
    label nUnsent = 0;
    for (std::size_t i : leaving)
    {
        packer rec;
        putMigrant
        (
            rec, P, i, values.at(i), sys_.neighbours().history(i), heldOf[i],
            wallsOf[P.gid[i]]
        );
        // to every neighbour whose mesh box holds it; the one whose cells hold it keeps it
        bool sent = false;
        for (std::size_t k = 0; k < domains.size(); ++k)
        {
            if (!expanded(domains[k].box, 1e-6*halo_.width()).contains(toVector(P.x[i])))
            {
                continue;
            }
            appendMigrant(out[k], rec);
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

    // The leaving particles become ghosts here (until the ghost exchange that follows): their
    // pairs with the particles staying keep their history through the next list build.
    if (!leaving.empty())
    {
        std::vector<char> isLeaving(n, 0);
        for (std::size_t i : leaving) isLeaving[i] = 1;
        std::vector<std::size_t> order;
        order.reserve(P.size());
        for (std::size_t i = 0; i < n; ++i) if (!isLeaving[i]) order.push_back(i);
        const std::size_t nStay = order.size();
        for (std::size_t i : leaving) order.push_back(i);
        for (std::size_t i = n; i < P.size(); ++i) order.push_back(i);
        P.permute(order);
        P.nOwned = nStay;
        values.keep(order, n, nStay);
        halo_.listsStale(true);
    }

    // Arrivals: their ghost copy here (if any) is replaced by the owned particle, with its
    // history; insertParticle rebuilds the lists (history carried by gid) and restores it.
    for (const migrant& a : arrivals)
    {
        for (std::size_t g = P.nOwned; g < P.size(); ++g)
        {
            if (P.gid[g] == a.r.init.gid) { P.remove(g); break; }
        }
        sys_.insertParticle(a.r, false);
        values.append(a.values);
        halo_.listsStale(false);
    }

    const label nNow = returnReduce(label(P.nOwned), sumOp<label>());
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
