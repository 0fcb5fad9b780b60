#include "thermalDEM/dem/system.hpp"

#include "thermalDEM/dem/inputValidation.hpp"

#include "thermalDEM/common/error.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace thermalDEM {

System::System(MaterialTable materials, DEMSettings settings)
:
    mats_(std::move(materials)), set_(std::move(settings))
{
    correction_ = conductionCorrections().select(set_.conductionCorrection);
    integrator_ = temperatureIntegrators().select(set_.temperatureIntegrator);
    release_.configure(0, set_.energyGainTolerance);
}

void System::log(const std::string& s) const
{
    if (set_.log) set_.log(s);
    else std::clog << s << std::flush;
}

std::int64_t System::addParticle(const ParticleInit& q, bool ghost)
{
    const std::int64_t gid = append(q, ghost);
    if (initialised_) rebuildLists();
    return gid;
}

std::int64_t System::append(const ParticleInit& q, bool ghost)
{
    if (q.material < 0 || q.material >= mats_.size())
    {
        throw InputError("particle " + str(q.gid), "material", str(q.material),
                         "an index in [0, " + str(mats_.size()) + ")");
    }
    ParticleInit c = q;
    if (c.gid < 0) c.gid = nextGid_;
    nextGid_ = std::max(nextGid_, c.gid + 1);
    const Material& m = mats_[c.material];
    p_.add(c, m.rho, m.cp, ghost);
    return c.gid;
}

void System::expectParticles(int material, double rMin, double rMax, double speed)
{
    if (material < 0 || material >= mats_.size())
        throw InputError("expected particles", "material", str(material),
                         "an index in [0, " + str(mats_.size()) + ")");
    if (!(std::isfinite(rMin) && rMin > 0 && std::isfinite(rMax) && rMax >= rMin))
        throw InputError("expected particles", "radii", str(rMin) + " " + str(rMax),
                         "finite radii 0 < rMin <= rMax [m]");
    if (!(std::isfinite(speed) && speed >= 0))
        throw InputError("expected particles", "speed", str(speed), "a finite value >= 0 [m/s]");
    expected_.push_back({material, rMin, rMax, speed});
}

int System::addWall(const PlaneWall& w)
{
    planes_.push_back(validatedPlane(w));
    return int(planes_.size()) - 1;
}

int System::addWall(const TriangleWall& w)
{
    validateMesh(w);
    meshes_.push_back(w);
    return int(meshes_.size()) - 1;
}

void System::setMeshVertices(int k, const std::vector<Vec3>& vertices)
{
    meshes_.at(k).vertices = vertices;
    if (initialised_) walls_.rebuild(p_, planes_, meshes_, set_.skin);
}

void System::initialise()
{
    mats_.finalise();
    table_.build(mats_, planes_, meshes_, correction_, set_.rollingFriction);
    validateParticles(p_, planes_);
    if (set_.skin <= 0)
    {
        double rmax = 0;
        for (double r : p_.radius) rmax = std::max(rmax, r);
        for (const ExpectedParticles& e : expected_) rmax = std::max(rmax, e.rMax);
        set_.skin = defaultSkin(rmax);
    }
    rebuildLists();
    validateOverlaps(p_, nl_, planes_, meshes_, walls_.triangles(),
                     set_.maxInitialOverlap);
    computeForces(ForcePass::setUp);
    assessStability();
    initialised_ = true;
}

void System::assessStability()
{
    report_ = thermalDEM::assessStability(p_, mats_, table_, planes_.size(), meshes_.size(), sumH_,
                                          set_, integrator_, expected_);
    set_.dt = report_.dt;       // dt 0: the advisor's limit
    release_.configure(report_.impactSpeed, set_.energyGainTolerance);
    log(report_.text());
    enforceStability(report_, set_, [this](const std::string& s) { log(s); });
}

void System::setTimeStep(double dt)
{
    if (!(std::isfinite(dt) && dt > 0))
        throw InputError("DEM time step", "dt", str(dt), "a finite value > 0 [s]");
    if (!initialised_) initialise();
    StabilityReport r = report_;
    r.dt = dt;
    enforceStability(r, set_, [this](const std::string& s) { log(s); });
    report_.dt = set_.dt = dt;
}

void System::rebuildLists()
{
    nl_.rebuild(p_, set_.skin, table_.anyRolling());
    walls_.rebuild(p_, planes_, meshes_, set_.skin);
}

void System::computeForces(ForcePass kind, std::size_t from)
{
    const std::size_t n = p_.size();
    ContactPass pass;
    pass.kind = kind;
    pass.dt = kind == ForcePass::step ? set_.dt : 0.0;
    pass.rolling = table_.anyRolling();
    pass.conduction = set_.conduction;
    pass.impactHeating = set_.impactHeating;
    pass.frictionalHeating = set_.frictionalHeating;
    // Sum of conductances per particle, for the stability report only: kept at set-up.
    if (kind == ForcePass::setUp)
    {
        sumH_.assign(n, 0.0);
        pass.sumH = &sumH_;
    }
    for (std::size_t i = from; i < n; ++i)
    {
        p_.f[i] = p_.fExt[i];
        p_.torque[i] = Vec3{};
        p_.Q[i] = p_.qExt[i];
    }
    pairs_.compute(p_, nl_, table_, pass, release_, ledger_);
    walls_.compute(p_, planes_, meshes_, table_, pass, release_, ledger_);
}

void System::step()
{
    run(1);
}

void System::run(long n)
{
    if (n <= 0) return;
    if (!initialised_) initialise();
    const double dt = set_.dt;
    const double halfSkin2 = 0.25 * set_.skin * set_.skin;        // (skin/2)^2
    // The exact-integration weights of this run's rates (frozen over it: the caller sets
    // beta, hS between runs). First half kick and drift in one pass, with the skin check of
    // the owned particles.
    refreshWeights(p_, dt, integrator_, relax_);
    bool moved = kickDrift(p_, dt, set_.gravity, nl_.buildPositions(p_), halfSkin2, relax_);
    for (long k = 0; k < n; ++k)
    {
        if (set_.afterDrift && set_.afterDrift(moved)) moved = true;   // a neighbour rebuilds
        collective_.apply(p_);
        const std::size_t nOwned = p_.nOwned;
        if (moved || nl_.needsRebuild(p_, nOwned)) rebuildLists();   // ghosts checked here
        computeForces(ForcePass::step, nOwned);
        // the second half kick and the temperature of this step; with the first half kick
        // and drift of the next in the same pass when there is one
        if (k + 1 < n)
            moved = kickHeatKickDrift(p_, dt, set_.gravity, integrator_, nl_.buildPositions(p_),
                                      halfSkin2, relax_);
        else
            kickHeat(p_, dt, set_.gravity, integrator_, relax_);
        time_ += dt;
        ++steps_;
    }
}

void System::holdStep(double dt)
{
    thermalDEM::holdStep(p_, dt);
}

void System::restoreLastForces(const std::vector<Vec3>& f, const std::vector<Vec3>& torque,
                               const std::vector<double>& Q)
{
    const std::size_t n = p_.nOwned;
    if (f.size() != n || torque.size() != n || Q.size() != n)
        throw InputError("restoreLastForces", "size", str(f.size()),
                         "one f, torque and Q per owned particle (" + str(n) + ")");
    for (std::size_t i = 0; i < n; ++i)
    {
        p_.f[i] = f[i];
        p_.torque[i] = torque[i];
        p_.Q[i] = Q[i];
    }
}

void System::resetExchange()
{
    std::fill(p_.fluidImpulse.begin(), p_.fluidImpulse.end(), Vec3{});
    std::fill(p_.fluidHeat.begin(), p_.fluidHeat.end(), 0.0);
}

EnergyBudget System::energy() const
{
    EnergyBudget E = bodyEnergies(p_, set_.gravity, ledger_);
    E.elastic = PairContacts::elasticEnergy(p_, nl_, table_);
    walls_.addElasticEnergy(E.elastic, p_, planes_, table_);
    return E;
}

void System::sortSpatially()
{
    const std::vector<std::size_t> order = spatialOrder(p_);
    if (order.empty()) return;
    const std::size_t n = order.size();
    p_.permute(order);
    if (sumH_.size() == n)
    {
        std::vector<double> s(n);
        for (std::size_t k = 0; k < n; ++k) s[k] = sumH_[order[k]];
        sumH_.swap(s);
    }
    rebuildLists();     // history follows by gid
}

ParticleRecord System::extractParticle(std::size_t i)
{
    ParticleRecord r = recordOf(p_, i, nl_, walls_);
    p_.remove(i);
    if (initialised_) rebuildLists();
    return r;
}

std::size_t System::insertParticle(const ParticleRecord& r, bool ghost)
{
    addParticle(r.init, ghost);
    const std::size_t i = std::size_t(indexOf(r.init.gid));
    restoreFields(p_, i, r);
    if (initialised_) restoreHistory(p_, i, r, nl_, walls_);
    return i;
}

System::CouplingFields System::coupling()
{
    return {p_.nOwned, p_.fExt.data(), p_.qExt.data(), p_.beta.data(), p_.uFluid.data(),
            p_.hS.data(), p_.TFluid.data()};
}

System::FluidExchange System::takeFluidExchange()
{
    FluidExchange x{p_.fluidImpulse, p_.fluidHeat};
    resetExchange();
    return x;
}

void System::replaceGhosts(const std::vector<ParticleInit>& ghosts)
{
    // no ghosts before and none now: the lists are those of the particles as they are
    const bool changed = !ghosts.empty() || p_.nGhost() > 0;
    p_.resize(p_.nOwned);
    for (const ParticleInit& g : ghosts) append(g, true);
    if (initialised_ && changed) rebuildLists();
}

bool System::restoreGhostHistory(std::int64_t gid, const std::vector<HistoryRecord>& pairs)
{
    std::size_t g = p_.nOwned;
    while (g < p_.size() && p_.gid[g] != gid) ++g;
    if (g == p_.size()) return false;
    ParticleRecord r;
    r.init = initOf(p_, g);
    r.ownPairs = pairs;
    // out of the arrays without a list build, so that the pairs its partners hold for it
    // are carried over by gid when it is put back
    p_.remove(g);
    insertParticle(r, true);
    return true;
}

void System::refreshGhosts(const std::vector<std::size_t>& index,
                           const std::vector<GhostState>& state)
{
    if (state.size() != index.size())
        throw InputError("refreshGhosts", "states", str(state.size()),
                         "one per ghost index (" + str(index.size()) + ")");
    for (std::size_t k = 0; k < index.size(); ++k)
    {
        const std::size_t g = index[k];
        if (g < p_.nOwned || g >= p_.size())
            throw InputError("refreshGhosts", "index", str(g),
                             "a ghost index in [" + str(p_.nOwned) + ", " + str(p_.size()) + ")");
        p_.x[g] = state[k].x;
        p_.v[g] = state[k].v;
        p_.omega[g] = state[k].omega;
        p_.T[g] = state[k].T;
    }
}

std::vector<ParticleRecord> System::removeOwned(const std::vector<std::size_t>& indices,
                                                bool keepAsGhosts)
{
    const std::size_t n = p_.nOwned;
    std::vector<char> leaving(n, 0);
    std::vector<ParticleRecord> out;
    for (std::size_t i : indices)
    {
        if (i >= n || leaving[i])
            throw InputError("removeOwned", "index", str(i),
                             "distinct owned indices in [0, " + str(n) + ")");
        leaving[i] = 1;
        out.push_back(recordOf(p_, i, nl_, walls_));
    }
    std::vector<std::size_t> order;
    order.reserve(p_.size());
    for (std::size_t i = 0; i < n; ++i) if (!leaving[i]) order.push_back(i);
    const std::size_t nStay = order.size();
    if (keepAsGhosts) order.insert(order.end(), indices.begin(), indices.end());
    for (std::size_t i = n; i < p_.size(); ++i) order.push_back(i);
    p_.permute(order);
    p_.nOwned = nStay;
    if (initialised_) rebuildLists();
    return out;
}

void System::insertOwned(const std::vector<ParticleRecord>& records)
{
    std::vector<std::size_t> at;
    for (const ParticleRecord& r : records)
    {
        for (std::size_t g = p_.nOwned; g < p_.size(); ++g)
            if (p_.gid[g] == r.init.gid) { p_.remove(g); break; }
        append(r.init, false);
    }
    // owned particles were appended at the end of the owned range, ghosts moved behind them
    for (const ParticleRecord& r : records)
    {
        const std::size_t i = std::size_t(indexOf(r.init.gid));
        restoreFields(p_, i, r);
        at.push_back(i);
    }
    if (!initialised_) return;
    rebuildLists();
    for (std::size_t k = 0; k < records.size(); ++k)
        restoreHistory(p_, at[k], records[k], nl_, walls_);
}

long System::indexOf(std::int64_t gid) const
{
    return thermalDEM::indexOf(p_, gid);
}

std::vector<ContactRecord> System::contactHistory() const
{
    return exportHistory(p_, nl_, walls_);
}

std::size_t System::restoreContactHistory(const std::vector<ContactRecord>& records)
{
    return importHistory(records, p_, nl_, walls_);
}

} // namespace thermalDEM
