// The DEM system: particles, materials, walls, settings, and step().
//
// Typical use (see tests/dem for complete examples):
//
//   MaterialTable mats;  int al = mats.add({...});
//   DEMSettings s;  s.dt = 1e-6;  s.gravity = {0, 0, -9.81};
//   System sys(mats, s);
//   sys.addParticle({...});  sys.addWall(PlaneWall{...});
//   sys.initialise();          // validates, logs the stability report, refuses unstable dt
//   for (...) {
//       auto& p = sys.particles();          // set p.beta, p.uFluid, p.hS, p.TFluid, p.fExt ...
//       sys.step();                         // one DEM step of s.dt
//   }
//   // read p.fluidImpulse[i], p.fluidHeat[i]; then sys.resetExchange()
//
// One step (velocity Verlet, forces from the half-step velocity):
//   v += dt/2 (f/m + g) and drag exactly; omega += dt/2 torque/I;  x += dt v;
//   rebuild the neighbour list if needed; f, torque, Q = contacts + fExt, qExt;
//   v += dt/2 (...) as above;  omega likewise;  T advanced by the selected integrator.
#pragma once

#include "dem/material.hpp"
#include "dem/neighbour.hpp"
#include "dem/particles.hpp"
#include "dem/stability.hpp"
#include "dem/walls.hpp"
#include "dem/conduction.hpp"
#include "dem/contact.hpp"

#include <functional>
#include <string>
#include <vector>

namespace thermalDEM {

enum class TemperatureIntegrator { explicitEuler, exponential };

// "explicit" (seed eq. 14) or "exponential" (convective term exact, stable at any dt).
const Selector<TemperatureIntegrator>& temperatureIntegrators();

struct DEMSettings
{
    double dt = 0;                          // DEM time step [s]
    Vec3 gravity{0, 0, -9.81};              // [m/s2]
    double skin = 0;                        // Verlet skin [m]; 0: 0.1 * largest radius
    bool rollingFriction = true;            // EPSD rolling torque where muRoll > 0
    bool conduction = true;                 // contact conduction
    std::string conductionCorrection = "none";      // none | ZhouYuZulli | Morris
    std::string temperatureIntegrator = "explicit"; // explicit | exponential
    bool frictionalHeating = false;         // Phi_mu of seed eq. 13
    bool impactHeating = false;             // Phi_impact of seed eq. 13 (damping work)
    // Stability
    double maxImpactSpeed = 0;              // [m/s]; 0: estimated from gravity, size, uFluid
    double rayleighFraction = 0.3;          // dt <= this * Rayleigh time
    double contactSteps = 20;               // dt <= Hertz contact time / this
    bool allowUnstableTimeStep = false;     // opt-out: only log the violation
    double energyGainTolerance = 0.02;      // contact released faster than e * approach * (1+tol)
    // Input checks
    double maxInitialOverlap = 0.05;        // largest overlap / smaller radius at start [-]
    // Log sink for the stability report etc.; empty: std::clog.
    std::function<void(const std::string&)> log;
    // Domain decomposition: called by step() after the drift, before the neighbour check and
    // the force pass, e.g. to refresh the ghosts' x, v, omega, T from their owners. Empty: none.
    std::function<void()> afterDrift;
};

// Everything a particle takes with it when it moves to another owner (domain decomposition):
// its state, its last forces (velocity Verlet needs them), its coupling fields, and the history
// of its contacts, keyed by partner gid, including the pairs its partners hold for it.
struct ParticleRecord
{
    ParticleInit init;
    Vec3 f, torque;
    double Q = 0;
    Vec3 fExt, uFluid, fluidImpulse;
    double qExt = 0, beta = 0, hS = 0, TFluid = 0, fluidHeat = 0;
    std::vector<HistoryRecord> ownPairs;        // pairs listed on this particle
    std::vector<HistoryRecord> heldByPartners;  // pairs listed on the partner (partner gid)
    struct Wall { bool mesh; std::uint32_t wall, tri; ContactState state; };
    std::vector<Wall> walls;
};

// Running sums of energies [J] for budgets and tests.
struct EnergyBudget
{
    double kinetic = 0, rotational = 0, gravity = 0, elastic = 0;
    double heat = 0;                // sum m c_p T over owned particles
    double dissipated = 0;          // work removed by damping and sliding (accumulated)
    double frictionHeat = 0;        // heat added by Phi_mu (accumulated)
    double impactHeat = 0;          // heat added by Phi_impact (accumulated)
    double wallHeat = 0;            // heat received from walls by conduction (accumulated)
    double conducted = 0;           // |heat| through particle-particle contacts (accumulated)
    double mechanical() const { return kinetic + rotational + gravity + elastic; }
};

// What the run detected about itself.
struct Diagnostics
{
    long energyGainContacts = 0;    // contacts that ended faster than they began (beyond e)
    double worstReboundRatio = 0;   // largest (release speed)/(e * approach speed) seen
    std::string lastWarning;
};

class System
{
public:
    System(MaterialTable materials, DEMSettings settings);

    // Set-up
    std::int64_t addParticle(const ParticleInit& p, bool ghost = false);
    int addWall(const PlaneWall& w);
    int addWall(const TriangleWall& w);
    // Validate input, compute the stability report, build the lists and the initial forces.
    void initialise();

    // One DEM step of settings().dt; run(n) = n steps.
    void step();
    void run(long n);

    // Access
    Particles& particles() { return p_; }
    const Particles& particles() const { return p_; }
    const MaterialTable& materials() const { return mats_; }
    const DEMSettings& settings() const { return set_; }
    const StabilityReport& stability() const { return report_; }
    const Diagnostics& diagnostics() const { return diag_; }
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

    // Contact history of every touching contact of the owned particles, for restart (and
    // migration): what a run must carry to continue bit for bit. Defined in dem/history.cpp.
    struct ContactRecord
    {
        enum Kind : int { pair = 0, plane = 1, triangle = 2 };
        std::int64_t gid;       // the particle
        int kind;
        std::int64_t other;     // partner gid (pair), plane index or mesh index
        int tri;                // triangle index (triangle), else 0
        ContactState state;
    };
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
    Diagnostics diag_;
    struct PairKernel { KernelCoefficients k; double cond; double e; };    // cond = 2 lambda_h corr
    std::vector<PairKernel> pairKernel_;                    // [matA * nMat + matB]
    struct PairTable { std::vector<double> Estar, Gstar, damp, tanRatio, mu, muRoll, rollDamping, cond; };
    PairTable pairTable_;                                   // the same, field by field
    std::vector<PairKernel> planeKernel_, meshKernel_;      // [wall * nMat + material]
    bool anyRolling_ = false;
    ConductionCorrection correction_ = ConductionCorrection::none;
    TemperatureIntegrator tint_ = TemperatureIntegrator::explicitEuler;
    // Wall contact candidates (within radius + skin at the last list build), CSR over owned
    // particles; wall = plane or mesh index, tri = triangle index (0 for planes); history beside.
    struct WallList
    {
        std::vector<std::uint32_t> start, wall, tri;
        std::vector<ContactState> state;
        std::vector<std::int64_t> ownerGid;     // gid of each owner index at the build
    };
    WallList planeList_, triList_;
    // Touching pairs of this step and the contact law's results for them (SoA, reused).
    struct ContactBatch
    {
        static constexpr std::size_t chunk = 2048;     // list entries per batch
        std::size_t n = 0;
        std::vector<std::uint32_t> i, e, k;        // owner, list entry, partner
        std::vector<std::uint32_t> pairType;       // matA * nMat + matB (several materials)
        std::vector<std::uint32_t> released;
        std::vector<std::uint8_t> touch;
        std::vector<double> fx, fy, fz, tx, ty, tz, mx, my, mz, q, h, damp, slip;
        void resize(std::size_t m)
        {
            for (auto* a : {&i, &e, &k, &released, &pairType}) a->resize(m);
            touch.resize(m);
            for (auto* a : {&fx, &fy, &fz, &tx, &ty, &tz, &mx, &my, &mz, &q, &h, &damp, &slip})
                a->resize(m);
        }
    };
    ContactBatch batch_;
    std::vector<double> sumH_;                  // per particle at set-up [W/K]
    bool trackConductance_ = true;
    double time_ = 0;
    long steps_ = 0;
    double dissipated_ = 0, frictionHeat_ = 0, impactHeat_ = 0, wallHeat_ = 0, conducted_ = 0;
    std::int64_t nextGid_ = 0;
    bool initialised_ = false;

    void validateParticles() const;
    void validateOverlaps() const;
    // A contact has ended: check it did not release more energy than e allows, reset history.
    void checkRelease(double& vn0, double vn, double e, const char* kind, std::size_t i, long other);
    void wallContact(std::size_t i, const Vec3& n, double delta, const PairKernel& K,
                     ContactState& s, const KernelOptions& opt, const WallThermal& th,
                     double dtHist);
    void assessStability();
    void rebuildLists();
    void rebuildWallLists();
    void computeForces(double dtHistory, std::size_t from = 0);
    void pairForces(double dtHistory);
    void collectContacts(std::size_t e0, std::size_t e1);
    template<bool Uniform, bool Rolling, bool Budget, bool Advance> void pairBatch(double dt);
    void scatterContacts(double dtHist);
    void planeForces(double dtHistory);
    void triangleForces(double dtHistory);
    void kickOne(std::size_t i, double h);
    void heatOne(std::size_t i, double dt);
    void log(const std::string& s) const;
};

} // namespace thermalDEM
