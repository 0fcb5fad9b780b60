/*---------------------------------------------------------------------------*\
Class
    Foam::thermalDEMCloud

Description
    The meeting point of OpenFOAM and libthermalDEM: owns the DEM system, reads
    constant/thermalDEMProperties, and maps between mesh fields and particles.

    Data flow of one coupling step (see thermalDEMFoam.C):

      prepare():  particles -> cells, at the start of a CFD step
        locate        particle centres in cells (walk from the last known cell)
        voidFraction  cell fluid fraction alpha (centre | divided mapping) and
                      each particle's own void fraction (cell | REV)
        interpolate   U, T at the particles (cell values weighted by the map)
        exchange      drag coefficient beta_i and convective conductance hS_i
        deposit       cell fields for the fluid equations:
                        Kd   = sum_i w beta_i / V         implicit drag  [kg/m3/s]
                        Fd   = Kd U^n - sum_i w J_i /(dt V)  explicit    [N/m3]
                        KT   = sum_i w G_i / V            implicit heat  [W/m3/K]
                        KTTp = sum_i w G_i T_i / V        explicit heat  [W/m3]

      (the fluid solves U, p, T with these)

      evolve():   cells -> particles, after the fluid solve
        interpolate   U, grad p, T of the new fluid state at the particles
        exchange      heat rate q_i = G_i (T_f,i - T_i)   (what the fluid lost)
        DEM           N = deltaT/demDeltaT sub-steps; drag beta (U_f - v)
                      integrated exactly by the DEM; impulses J_i accumulated

    Heat is exchanged exactly: G_i = m c (1 - exp(-hS dt/(m c)))/dt is the
    exponential-integrator conductance over the CFD step, the fluid takes it
    implicitly and the particle receives the same amount, so the sum of what
    the particles gain equals what the fluid loses to round-off, at any dt.
    Momentum: the particles' impulses of one step are deposited explicitly in
    the next, and Kd (U^n - U) adds implicit stability (zero at steady state).

    Without constant/thermalDEMProperties the cloud is inactive: alpha = 1 and
    every exchange field is zero, so the solver reduces to pimpleFoam.
\*---------------------------------------------------------------------------*/
#ifndef thermalDEMCloud_H
#define thermalDEMCloud_H

#include "fvCFD.H"
#include "IOdictionary.H"
#include "meshSearch.H"
#include "uniformDimensionedFields.H"

#include "phaseClock.H"

#include "dem/system.hpp"
#include "exchange/cellVoidFraction.hpp"
#include "exchange/convection.hpp"
#include "exchange/drag.hpp"

#include <memory>
#include <vector>

namespace Foam
{

class thermalDEMCloud
{
public:

    //- Properties of the carrier fluid (SI), from constant/transportProperties
    struct fluidProperties
    {
        scalar rho = 1;      // [kg/m3]
        scalar nu = 0;       // [m2/s]
        scalar Cp = 0;       // [J/(kg K)]
        scalar kappa = 0;    // [W/(m K)]
    };

private:

    const fvMesh& mesh_;
    const volVectorField& U_;
    const volScalarField& p_;
    const volScalarField* T_;          // null without an energy equation
    fluidProperties fluid_;
    vector g_;

    bool active_;
    autoPtr<IOdictionary> dict_;
    word cloudName_;
    scalar demDeltaT_ = 0;
    label nSubSteps_ = 0;
    scalar alphaMin_ = 0;
    bool frozen_ = false;
    label startTimeIndex_ = 0;
    bool radiationWarned_ = false;

    std::unique_ptr<thermalDEM::System> sys_;
    autoPtr<meshSearch> search_;
    boundBox localBox_;             // this rank's mesh points, a little inflated

    // The cell holding x by the tree search, or -1: only points inside localBox_ are searched
    // (OpenFOAM's octree, asked about a point outside its box, tests every cell of the
    // nearest leaf: most ghost points of a decomposed run are such points)
    label treeFindCell(const point& x) const
    {
        return localBox_.contains(x) ? search_->findCell(x, -1) : -1;
    }

    // Models, selected by name
    thermalDEM::exchange::DragLaw drag_ = nullptr;
    thermalDEM::exchange::DragCoeffs dragCoeffs_;
    thermalDEM::exchange::NusseltLaw nusselt_ = nullptr;
    thermalDEM::exchange::CellMapping mapping_ = nullptr;
    bool revVoidFraction_ = false;
    scalar revRadius_ = 0;

    // Per particle (index of the DEM's particle arrays)
    std::vector<long> cell_;
    std::vector<double> eps_, G_, Re_, h_;
    thermalDEM::exchange::ParticleCellMap map_;

    // Cell fields
    volScalarField alpha_;
    volScalarField Kd_;
    volVectorField Fd_;
    volScalarField KT_;
    volScalarField KTTp_;

    // Energy budget [J], cumulative since the run started
    scalar heatToParticles_ = 0;      // convection, fluid -> particles
    // Mechanism budget [J], cumulative: heat moved by each mechanism (absolute values)
    scalar budgetConvection_ = 0, budgetConduction_ = 0, budgetWall_ = 0;
    double wallHeatLast_ = 0;
    scalar lastStepDeltaT_ = 0;       // CFD step of the last evolve() [s]

    mutable phaseClock clock_;      // mutable: const exchanges add their communication time

    // Domain decomposition (thermalDEMCloudParallel.C): each rank owns the particles whose
    // centres are in its cells; owned particles within halo_ of a processor patch are copied
    // to that neighbour as ghosts every CFD step, their x, v, omega, T refreshed every DEM
    // sub-step (DEMSettings::afterDrift); those that left migrate after the sub-steps.
    struct neighbourDomain
    {
        label proc = -1;                        // neighbour rank
        boundBox box;                           // its mesh's bounding box
        std::vector<std::size_t> send;          // owned indices sent to it as ghosts
        std::vector<std::int64_t> ghostGid;     // gids of its ghosts here, in received order
        std::vector<std::size_t> ghost;         // their particle indices
    };
    std::vector<neighbourDomain> domains_;
    List<boundBox> rankBoxes_;          // every rank's mesh bounding box (O(ranks) data)
    DynamicList<boundBox> patchBoxes_;  // this rank's processor patches
    scalar rMax_ = 0;                   // largest particle radius, all ranks [m]
    scalar reach_ = 0;                  // ranks within this of our box are neighbours [m]
    scalar motion_ = 0;                 // motion budget over one CFD step [m]
    scalar halo_ = 0;                   // ghost layer width [m]
    label nGlobal_ = 0;                 // particles over all ranks (conserved)
    bool listsStale_ = false;           // particles moved between owned and ghost since the
                                        // last neighbour-list build
    std::vector<thermalDEM::Vec3> xExchanged_;  // owned centres at the last ghost exchange
    label motionWarnings_ = 0;
    label nMigrated_ = 0;               // particles that changed rank, cumulative
    std::vector<List<scalar>> refreshSend_, refreshRecv_;    // buffers of refreshGhosts()

    void setUpDomains();
    void addNeighbours();
    void keepLocal(vectorField& x, vectorField& v, vectorField& omega, scalarField& d,
                   scalarField& T, labelList& id) const;
    void updateHalo(scalar dt);
    void exchangeGhosts();
    void refreshGhosts();
    // Per-particle values (width doubles per particle, indexed like the DEM's arrays) between
    // owners and their ghosts: copied from each owner to its ghosts, or summed from the ghosts
    // into their owner. No-ops without neighbours.
    void copyToGhosts(std::vector<double>& v, int width) const;
    void sumFromGhosts(std::vector<double>& v, int width) const;
    void migrate();
    void syncGhostHistory();
    void gatherPatch(const polyPatch& pp, pointField& pts, faceList& faces) const;

    // State read at a restart, applied after the system is initialised
    struct restartState
    {
        vectorField f, torque;
        scalarField Q;
        std::vector<thermalDEM::System::ContactRecord> history;
    };
    autoPtr<restartState> restart_;

    // Set-up
    void readSettings();
    void buildSystem();
    void addWalls();
    void addParticles();
    void addPlanes(const word& name, const pointField& pts, const faceList& faces,
                   const thermalDEM::TriangleWall& w);
    vectorField fillRegion(const dictionary& fillDict, scalar radius) const;
    [[noreturn]] void fail(const std::string& msg) const;
    void checkSubSteps(scalar dt);
    word writeBeforeStop() const;
    void restoreRestartState();
    void writeContactHistory(const fileName& file) const;
    static std::vector<thermalDEM::System::ContactRecord> readContactHistory(const fileName&);
    void warnRadiation();

    // Steps of a coupling step
    void locate();
    void voidFraction();
    // A cell field at each owned particle through its cell map, over the ranks: the cells a
    // particle's volume lies in may be on a neighbour, which holds the particle as a ghost
    template<class Type>
    std::vector<Type> atParticles(const GeometricField<Type, fvPatchField, volMesh>& f) const;
    void exchangeCoefficients(scalar dt);
    void depositImpulses(scalar dt);

public:

    thermalDEMCloud
    (
        const volVectorField& U,
        const volScalarField& p,
        const volScalarField* T,
        const fluidProperties& fluid,
        const uniformDimensionedVectorField& g
    );

    //- Is there a cloud (constant/thermalDEMProperties present)?
    bool active() const { return active_; }

    //- Particles -> cells, at the start of a CFD step of size dt
    void prepare(scalar dt);

    //- Cells -> particles and the DEM sub-steps, after the fluid solve
    void evolve(scalar dt);

    //- Write the particles in OpenFOAM's lagrangian format (at write times)
    void writeParticles() const;

    // Access
    const volScalarField& alpha() const { return alpha_; }
    const volScalarField& Kd() const { return Kd_; }
    const volVectorField& Fd() const { return Fd_; }
    const volScalarField& KT() const { return KT_; }
    const volScalarField& KTTp() const { return KTTp_; }
    const thermalDEM::System& system() const { return *sys_; }
    phaseClock& clock() { return clock_; }
    const phaseClock& clock() const { return clock_; }

    //- Peak memory; decomposed runs: per rank, and the communication time of the phases
    void printResources(Ostream& os) const;
    //- Heat convected to the particles, all ranks [J] (collective in parallel)
    scalar heatToParticles() const { return returnReduce(heatToParticles_, sumOp<scalar>()); }
    label nParticles() const { return active_ ? label(sys_->particles().nOwned) : 0; }
    //- Particles over all ranks (collective in parallel)
    label nGlobalParticles() const { return returnReduce(nParticles(), sumOp<label>()); }

    //- Heat moved by each particle mechanism since the start [J], all ranks (collective):
    //  convection |q_i| dt; particle-particle conduction |heat through each contact|
    //  (counted by the DEM at every sub-step); particle-wall conduction |change of the
    //  walls' heat| per CFD step
    struct heatBudget
    {
        scalar convection = 0, conduction = 0, wallConduction = 0;
        bool conductionOn = false;
    };
    heatBudget budget() const;

    //- Particle statistics for bed.dat
    struct bedStatistics
    {
        scalar Tmean = 0, Tmin = 0, Tmax = 0, porosity = 1, h = 0, Re = 0;
        scalar storedHeat = 0;        // sum m c T [J]
        scalar wallHeat = 0;          // heat from walls by contact conduction, cumulative [J]
    };
    bedStatistics statistics() const;
};

} // namespace Foam

#endif
