// The DEM system: the orchestrator of a step over its components (pair and wall contacts,
// integrator, stability advisor, energy ledger, particle transfer, contact history).
//
// Typical use (see tests/dem for complete examples):
//
//   MaterialTable mats;  int al = mats.add({...});
//   DEMSettings s;  s.dt = 1e-6;  s.gravity = {0, 0, -9.81};
//   System sys(mats, s);
//   sys.addParticle({...});  sys.addWall(PlaneWall{...});
//   sys.initialise();          // validates, logs the stability report, refuses unstable dt
//   for (...) {
//       auto c = sys.coupling();            // set c.beta[i], c.uFluid[i], c.hS[i], c.fExt[i] ...
//       sys.step();                         // one DEM step of s.dt
//   }
//   auto x = sys.takeFluidExchange();       // x.impulse[i], x.heat[i]; zeroed in the system
//
// One step (velocity Verlet, forces from the half-step velocity; dem/integrator.hpp):
//   v += dt/2 (f/m + g) and drag exactly; omega += dt/2 torque/I;  x += dt v;
//   rebuild the neighbour list if needed; f, torque, Q = contacts + fExt, qExt;
//   v += dt/2 (...) as above;  omega likewise;  T advanced by the selected integrator.
#pragma once

#include "thermalDEM/dem/collectiveResponse.hpp"
#include "thermalDEM/dem/contactHistory.hpp"
#include "thermalDEM/dem/contactPass.hpp"
#include "thermalDEM/dem/energyLedger.hpp"
#include "thermalDEM/dem/integrator.hpp"
#include "thermalDEM/dem/material.hpp"
#include "thermalDEM/dem/neighbour.hpp"
#include "thermalDEM/dem/pairContacts.hpp"
#include "thermalDEM/dem/pairTable.hpp"
#include "thermalDEM/dem/particleTransfer.hpp"
#include "thermalDEM/dem/particles.hpp"
#include "thermalDEM/dem/releaseCheck.hpp"
#include "thermalDEM/dem/settings.hpp"
#include "thermalDEM/dem/stability.hpp"
#include "thermalDEM/dem/wallContacts.hpp"
#include "thermalDEM/dem/walls.hpp"
#include "thermalDEM/dem/conduction.hpp"
#include "thermalDEM/dem/contact.hpp"

#include <string>
#include <vector>

namespace thermalDEM {

class System
{
public:
    System(MaterialTable materials, DEMSettings settings);

    // Set-up
    std::int64_t addParticle(const ParticleInit& p, bool ghost = false);
    int addWall(const PlaneWall& w);
    int addWall(const TriangleWall& w);
    // Particles of this material and radii [m] that may be added later (e.g. injected): the
    // stability report and the default skin cover them; speed [m/s] is the largest they may
    // hit something at (it bounds the estimated impact speed from below). Before initialise().
    void expectParticles(int material, double rMin, double rMax, double speed = 0);
    // Validate input, compute the stability report, build the lists and the initial forces.
    // Settings dt 0: dt becomes the report's dtLimit (the largest step the advisor accepts).
    void initialise();

    // A new DEM step dt for the steps that follow (e.g. a CFD step that changed), checked
    // against the stability report's limits like the first (throws InputError above them
    // unless allowUnstableTimeStep). Initialises the system first if needed.
    void setTimeStep(double dt);

    // One DEM step of settings().dt; run(n) = n steps.
    void step();
    void run(long n);
    // A step of dt of a held (frozen) bed: no motion, no contacts; the drag impulse the
    // owned particles resist with and their heating by qExt (dem/integrator.hpp, holdStep).
    // time() and steps() do not advance.
    void holdStep(double dt);

    // Access, read-only: the particle arrays and the lists are the system's own. Callers
    // write through the narrow calls below (coupling(), takeFluidExchange(), replaceGhosts(),
    // refreshGhosts(), removeOwned(), insertOwned(), restoreLastForces(), holdStep() ...);
    // initial states are given as ParticleInit to addParticle().
    const Particles& view() const { return p_; }
    const MaterialTable& materials() const { return mats_; }
    const DEMSettings& settings() const { return set_; }
    const StabilityReport& stability() const { return report_; }
    const Diagnostics& diagnostics() const { return release_.diagnostics(); }
    const NeighbourList& neighbours() const { return nl_; }
    const std::vector<PlaneWall>& planes() const { return planes_; }
    const std::vector<TriangleWall>& meshes() const { return meshes_; }
    double time() const { return time_; }
    long steps() const { return steps_; }

    // Energies now (elastic: stored in normal and tangential springs).
    EnergyBudget energy() const;

    // Redo the stability report with the coupling fields as they are now (hS, beta, uFluid set
    // after initialise()); conductances are those of the set-up. Throws like initialise().
    const StabilityReport& reassessStability() { assessStability(); return report_; }

    // Zero fluidImpulse and fluidHeat (call after the fluid has taken them).
    void resetExchange();

    // Move the triangles of mesh k (same connectivity); e.g. a moving mesh patch.
    void setMeshVertices(int k, const std::vector<Vec3>& vertices);

    // Reorder particles along cells (better cache use). Indices change, gids do not.
    // Never called by step(); call between steps when convenient.
    void sortSpatially();

    // Index of the particle with this gid, or -1.
    long indexOf(std::int64_t gid) const;

    // Migration: take particle i out (with its contact history), or put a record in (as owned
    // or ghost). extract + insert of the same record continues the run as if nothing happened.
    ParticleRecord extractParticle(std::size_t i);
    std::size_t insertParticle(const ParticleRecord& r, bool ghost = false);

    // --- Narrow API for the coupling and for a domain-decomposed caller ------------------
    // Each replaces a direct edit of the particle arrays the solver once made:

    // The coupling fields of the owned particles, writable, nothing else. Replaces the
    // writes P.fExt[i], P.qExt[i], P.beta[i], P.uFluid[i], P.hS[i], P.TFluid[i].
    struct CouplingFields
    {
        std::size_t n;                  // owned particles
        Vec3* fExt; double* qExt; double* beta; Vec3* uFluid; double* hS; double* TFluid;
    };
    CouplingFields coupling();

    // The fluid's response to the collective motion of each cell's particles over the DEM
    // steps of one coupling step (dem/collectiveResponse.hpp): group[i] the cell of owned
    // particle i (-1: none), r[i] = (1 - alpha_i)/alpha_i. Call after the coupling fields are
    // set and before run(); ends with endCollectiveResponse() or the next begin.
    void beginCollectiveResponse(std::vector<long> group, std::vector<double> r)
    {
        collective_.begin(p_, std::move(group), std::move(r));
    }
    void endCollectiveResponse() { collective_.end(); }
    // Its stability limit on the DEM step [s] (infinite without a response)
    double collectiveStableStep() const { return collective_.stableStep(p_); }

    // What the fluid takes: fluidImpulse [N s] and fluidHeat [J] of every particle (owned,
    // then ghosts) accumulated since the last call, zeroed here. Replaces reading
    // P.fluidImpulse, P.fluidHeat then resetExchange().
    struct FluidExchange { std::vector<Vec3> impulse; std::vector<double> heat; };
    FluidExchange takeFluidExchange();

    // Replace all ghosts by these and build the lists once (history of ghost pairs that stay,
    // same gids, carried over); no build when there were no ghosts and there are none now.
    // Replaces P.resize(P.nOwned), P.add(..., true) and the last
    // addParticle(.., true) or the extractParticle(P.nOwned) trick of exchangeGhosts.
    void replaceGhosts(const std::vector<ParticleInit>& ghosts);

    // New x, v, omega, T of ghosts: state[k] goes to particle index[k] (>= nOwned). Replaces
    // the writes P.x[g], P.v[g], P.omega[g], P.T[g] of refreshGhosts.
    struct GhostState { Vec3 x, v, omega; double T = 0; };
    void refreshGhosts(const std::vector<std::size_t>& index, const std::vector<GhostState>& state);

    // The pairs listed on the ghost of this gid get this history (from its owner, e.g. at a
    // restart, where each rank restored only the pairs listed on its owned particles): the
    // ghost is put back with it, the pairs its partners hold for it keep theirs. False if
    // there is no such ghost.
    bool restoreGhostHistory(std::int64_t gid, const std::vector<HistoryRecord>& pairs);

    // Touching contacts listed on particle i (partner gid and history).
    std::vector<HistoryRecord> pairHistory(std::size_t i) const { return nl_.history(i); }

    // Take the owned particles at these indices out, with their contact history (records in
    // the order given); the others keep their order. keepAsGhosts: they stay as ghosts (after
    // the other owned particles) so that pairs with them keep their history until the next
    // replaceGhosts(). Replaces P.permute(order), P.nOwned = nStay and the history gathering
    // of migrate.
    std::vector<ParticleRecord> removeOwned(const std::vector<std::size_t>& indices,
                                            bool keepAsGhosts = false);

    // Put records in as owned particles (a ghost of the same gid is replaced), build the lists
    // once and restore their history. Replaces P.remove(g) + insertParticle(r, false) of
    // migrate; appended in the order given.
    void insertOwned(const std::vector<ParticleRecord>& records);

    // At a restart: the last step's force, torque and heat rate of the owned particles
    // (velocity Verlet's first half kick uses them), indexed like them.
    void restoreLastForces(const std::vector<Vec3>& f, const std::vector<Vec3>& torque,
                           const std::vector<double>& Q);

    // Contact history of every touching contact of the owned particles, for restart (and
    // migration): what a run must carry to continue bit for bit (dem/contactHistory.hpp).
    using ContactRecord = thermalDEM::ContactRecord;
    std::vector<ContactRecord> contactHistory() const;
    // Put records back after initialise(); records of contacts not in the lists (particles
    // no longer near each other) are ignored. Returns the wall records applied plus the pair
    // records handed to the neighbour list.
    std::size_t restoreContactHistory(const std::vector<ContactRecord>& records);

private:
    MaterialTable mats_;
    DEMSettings set_;
    Particles p_;
    NeighbourList nl_;
    std::vector<PlaneWall> planes_;
    std::vector<TriangleWall> meshes_;
    StabilityReport report_;
    PairTable table_;
    PairContacts pairs_;
    WallContacts walls_;
    ReleaseCheck release_;
    EnergyLedger ledger_;
    CollectiveResponse collective_;
    RelaxWeights relax_;                        // integrator weights kept over a coupling step
    ConductionCorrection correction_ = ConductionCorrection::none;
    TemperatureIntegrator integrator_ = TemperatureIntegrator::explicitEuler;
    std::vector<double> sumH_;
    std::vector<ExpectedParticles> expected_;  // particles that may be added later                  // conductance sum per particle at set-up [W/K]
    double time_ = 0;
    long steps_ = 0;
    std::int64_t nextGid_ = 0;
    bool initialised_ = false;

    // Append a particle to the arrays (checks its material, assigns a gid); no list build.
    std::int64_t append(const ParticleInit& p, bool ghost);
    void assessStability();
    void rebuildLists();
    // Contact forces, torques and heat rates of all particles; f = fExt, torque = 0, Q = qExt
    // first for the particles from index `from` on (the step has done it for the others).
    void computeForces(ForcePass kind, std::size_t from = 0);
    void log(const std::string& s) const;
};

} // namespace thermalDEM
