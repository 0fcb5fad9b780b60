#include "cloudReport.H"

#include <cstdio>
#include <fstream>

void Foam::cloudReport::addStep(const thermalDEM::System& sys, scalar dt)
{
    const auto& P = sys.view();
    const auto E = sys.energy();
    double conv = 0;
    for (std::size_t i = 0; i < P.nOwned; ++i) conv += std::abs(P.qExt[i]);
    budgetConvection_ += conv*dt;
    budgetWall_ += std::abs(E.wallHeat - wallHeatLast_);
    budgetConduction_ = E.conducted;
    wallHeatLast_ = E.wallHeat;
}


Foam::heatBudget Foam::cloudReport::budget(bool conductionOn) const
{
    heatBudget b;
    b.convection = returnReduce(budgetConvection_, sumOp<scalar>());
    b.conduction = returnReduce(budgetConduction_, sumOp<scalar>());
    b.wallConduction = returnReduce(budgetWall_, sumOp<scalar>());
    b.conductionOn = conductionOn;
    return b;
}


Foam::bedStatistics Foam::cloudReport::statistics
(
    const thermalDEM::System& sys,
    const particleCouplingValues& values
) const
{
    bedStatistics s;
    const auto& P = sys.view();
    const std::size_t n = P.nOwned;
    s.Tmin = GREAT;
    s.Tmax = -GREAT;
    s.porosity = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        s.Tmean += P.T[i];
        s.Tmin = min(s.Tmin, P.T[i]);
        s.Tmax = max(s.Tmax, P.T[i]);
        s.porosity += values.eps.size() == n ? values.eps[i] : 1;
        s.h += values.h.size() == n ? values.h[i] : 0;
        s.Re += values.Re.size() == n ? values.Re[i] : 0;
        s.storedHeat += P.T[i]/P.invHeatCapacity[i];
    }
    s.wallHeat = sys.energy().wallHeat;
    // sums over the ranks (each particle is owned by one)
    const label nAll = returnReduce(label(n), sumOp<label>());
    List<scalar> sums({s.Tmean, s.porosity, s.h, s.Re, s.storedHeat, s.wallHeat});
    Pstream::listCombineGather(sums, plusEqOp<scalar>());
    Pstream::listCombineScatter(sums);
    s.Tmean = sums[0]; s.porosity = sums[1]; s.h = sums[2]; s.Re = sums[3];
    s.storedHeat = sums[4]; s.wallHeat = sums[5];
    reduce(s.Tmin, minOp<scalar>());
    reduce(s.Tmax, maxOp<scalar>());
    if (nAll == 0)
    {
        // no particle left (all escaped, say): no means, but the heats still count
        bedStatistics none;
        none.wallHeat = s.wallHeat;
        return none;
    }
    s.Tmean /= nAll;
    s.porosity /= nAll;
    s.h /= nAll;
    s.Re /= nAll;
    return s;
}


void Foam::cloudReport::warnRadiation
(
    const thermalDEM::System& sys,
    const volScalarField* T,
    const Time& time
)
{
    if (radiationWarned_) return;
    const auto& P = sys.view();
    scalar Tmax = T ? gMax(T->primitiveField()) : -GREAT;
    for (std::size_t i = 0; i < P.nOwned; ++i) Tmax = max(Tmax, P.T[i]);
    Tmax = returnReduce(Tmax, maxOp<scalar>());
    if (Tmax > 673.15)
    {
        radiationWarned_ = true;
        WarningInFunction
            << "temperature " << Tmax << " K exceeds 673.15 K (400 C) at t = "
            << time.timeName() << ": radiation, which thermalDEMFoam does not model,"
            << " is no longer negligible (the seed neglects it below 400 C)" << endl;
    }
}


void Foam::cloudReport::printResources(Ostream& os, label n, const phaseClock& clock)
{
    // peak resident memory of this process (VmHWM of /proc/self/status) [MB]
    scalar peakMB = 0;
    {
        std::ifstream status("/proc/self/status");
        std::string key;
        while (status >> key)
        {
            if (key == "VmHWM:") { status >> peakMB; peakMB /= 1024; break; }
        }
    }
    // The branch stays: it chooses what the closing line says (one rank: memory and particles;
    // decomposed: communication share and per-rank ranges, which mean nothing on one rank)
    if (!Pstream::parRun())
    {
        char mb[32];
        snprintf(mb, sizeof mb, "%.4g", peakMB);
        os  << "thermalDEM: peak memory " << mb << " MB, " << n << " particles" << nl << endl;
        return;
    }
    const scalar c = clock.communication(), t = clock.total();
    const scalar share = t > 0 ? c/t : 0;
    // 3 significant digits: what a reader compares
    const scalar cMax = returnReduce(c, maxOp<scalar>());
    const scalar shareMin = 100*returnReduce(share, minOp<scalar>());
    const scalar shareMax = 100*returnReduce(share, maxOp<scalar>());
    const scalar mbMin = returnReduce(peakMB, minOp<scalar>());
    const scalar mbMax = returnReduce(peakMB, maxOp<scalar>());
    char line[256];
    snprintf(line, sizeof line, "%.3g s on the slowest rank, share of the phases' time %s %% to"
             " %s %% over the ranks", cMax, phaseClock::percent(shareMin).c_str(),
             phaseClock::percent(shareMax).c_str());
    os  << "thermalDEM: communication (ghost exchange and refresh, migration, cell-map sums;"
        << " waiting for the other ranks included): " << line << nl;
    // the part a rank spends waiting at the refresh shows which rank computes faster
    const scalar r = clock.refresh(), w = clock.refreshWait();
    snprintf(line, sizeof line, "%.3g to %.3g s over the ranks, of which waiting for the"
             " other ranks' ghosts %.3g to %.3g s", returnReduce(r, minOp<scalar>()),
             returnReduce(r, maxOp<scalar>()), returnReduce(w, minOp<scalar>()),
             returnReduce(w, maxOp<scalar>()));
    os  << "thermalDEM: of it, the ghost refresh of every DEM sub-step: " << line << nl;
    snprintf(line, sizeof line, "%.4g to %.4g", mbMin, mbMax);
    os  << "thermalDEM: peak memory per rank " << line << " MB, particles per rank "
        << returnReduce(n, minOp<label>()) << " to " << returnReduce(n, maxOp<label>())
        << nl << endl;
}
