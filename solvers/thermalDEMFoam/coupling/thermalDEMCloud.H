/*---------------------------------------------------------------------------*\
Class
    Foam::thermalDEMCloud

Description
    The meeting point of OpenFOAM and libthermalDEM: owns the DEM system and
    the coupling's parts, and orders and times the phases of a coupling step.
    Each phase is done by its own part (cloudSettings, demWalls,
    particleSources, particleLocator, particleCellMap, fluidParticleExchange,
    halo, migration, cloudIO, cloudReport; see README.md, Layout).

    Data flow of one coupling step (see thermalDEMFoam.C):

      prepare():  particles -> cells, at the start of a CFD step
        inject        the particles that enter in this step (injection {}) and
                      their ghosts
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
        DEM           N sub-steps of the DEM step (stepChoice.H); drag beta (U_f - v)
                      integrated exactly by the DEM; impulses J_i accumulated
        deposit       Fd from the impulses
        migrate       particles that left the rank's cells, then the ghosts
                      (nothing on one rank)

    A phase that finds the run cannot go on requests a stop (runStop) and
    returns; the solver writes the state and stops (stopRun.H). An error the
    library throws during a step does the same (guarded).

    The exchange laws and the exactness of the heat exchange: fluidParticleExchange.H.

    Without constant/thermalDEMProperties the cloud is inactive: alpha = 1 and
    every exchange field is zero, so the solver reduces to pimpleFoam.
\*---------------------------------------------------------------------------*/
#ifndef thermalDEMCloud_H
#define thermalDEMCloud_H

#include "particleKinds.H"
#include "fvCFD.H"
#include "IOdictionary.H"
#include "uniformDimensionedFields.H"

#include "cloudReport.H"
#include "cloudSettings.H"
#include "couplingLimit.H"
#include "faultTest.H"
#include "fluidParticleExchange.H"
#include "particleCellMap.H"
#include "particleCouplingValues.H"
#include "particleEscape.H"
#include "particleInjection.H"
#include "particleLocator.H"
#include "phaseClock.H"
#include "registeredCloud.H"
#include "runStop.H"
#include "parallel/halo.H"
#include "parallel/migration.H"

#include "thermalDEM/dem/system.hpp"

#include <memory>

namespace Foam
{

class thermalDEMCloud
{
public:

    using fluidProperties = carrierFluid;
    using heatBudget = Foam::heatBudget;
    using bedStatistics = Foam::bedStatistics;

private:

    const fvMesh& mesh_;
    const volVectorField& U_;
    const volScalarField& pKinematic_;  // p/rho, without the hydrostatic head [m2/s2]
    const volScalarField* T_;           // null without an energy equation
    const fluidProperties fluid_;
    const vector g_;

    const bool active_;
    autoPtr<IOdictionary> dict_;
    cloudSettings settings_;
    std::unique_ptr<stepChoice> steps_; // CFD and DEM steps, from settings_.demStep
    bool adjustTimeStep_ = false;       // controlDict adjustTimeStep
    word cfdBound_ = "deltaT";          // what bound the CFD step (chooseDeltaT)
    label nSubSteps_ = 0;

    // The parts, in the order of a coupling step's data flow
    std::unique_ptr<thermalDEM::System> sys_;
    std::unique_ptr<particleLocator> locator_;
    std::unique_ptr<halo> halo_;
    std::unique_ptr<migration> migration_;
    std::unique_ptr<particleEscape> escape_;
    std::unique_ptr<particleInjection> injection_;
    std::unique_ptr<particleCellMap> cellMap_;
    std::unique_ptr<fluidParticleExchange> exchange_;
    std::unique_ptr<couplingLimit> couplingLimit_;
    List<particleKind> kinds_;          // of particles {}, in order (the kind field)
    particleCouplingValues values_;     // per owned particle, beside the DEM's arrays

    // Cell fields
    volScalarField alpha_;
    volScalarField Kd_;
    volVectorField Fd_;
    volScalarField KT_;
    volScalarField KTTp_;

    cloudReport report_;
    phaseClock clock_;
    runStop stop_;
    faultTest fault_;                   // THERMALDEM_FAULT_AT: the suite's library error

    //- The particles in the mesh's registry, for cloudInfo and vtkCloud
    std::unique_ptr<registeredCloud> registered_;

    void buildSystem();
    //- The advisor's DEM step limit (smallest over ranks) to the step choice
    void setStepLimit();
    //- The DEM sub-steps of a CFD step dt and the DEM step (System::setTimeStep); a stop
    //  request if dt is not a whole multiple of a fixed demDeltaT or the step is refused
    void checkSubSteps(scalar dt);

    // Phases of a coupling step
    //- The particles that enter at the start of the CFD step of size dt, with their ghosts
    void inject(scalar dt);
    void locate();
    void voidFraction();
    void exchangeCoefficients(scalar dt);
    void interpolate(scalar dt);
    //- The DEM sub-steps (or a held bed's step); returns the particles' drag impulses
    std::vector<thermalDEM::Vec3> moveParticles(scalar dt);

    //- Run a coupling phase; an error the library throws in it (a law refusing its input,
    //  a failed consistency check) becomes a stop request naming the phase and the time, so
    //  that the solver writes the state reached (stopRun.H). In parallel the other ranks
    //  may be waiting in an exchange this rank will not reach: the run stops at once with
    //  the message (FatalError ends every rank) and the last written time holds the state.
    template<class Phase>
    void guarded(const char* phase, Phase&& run);
    void prepareStep(scalar dt);
    void evolveStep(scalar dt);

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

    //- adjustTimeStep yes: the CFD step [s] from the Courant step and maxDeltaT, within the
    //  coupling limit, a whole number of DEM steps (stepChoice)
    scalar chooseDeltaT(scalar courant, scalar maxDeltaT);

    //- The largest CFD step the fluid-particle coupling allows [s]
    scalar maxCouplingDeltaT() const;

    //- Particles -> cells, at the start of a CFD step of size dt
    void prepare(scalar dt);

    //- Cells -> particles and the DEM sub-steps, after the fluid solve
    void evolve(scalar dt);

    //- Has a phase found that the run cannot go on? The solver then writes the state and
    //  stops with the request's message (stopRun.H)
    bool stopRequested() const { return stop_.requested(); }
    const runStop& stopRequest() const { return stop_; }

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
    void printResources(Ostream& os) const
    {
        cloudReport::printResources(os, nParticles(), clock_);
    }
    //- What the particles that left through escapePatches carried out since the start
    particleEscape::carriedOut escaped() const
    {
        return escape_ ? escape_->total() : particleEscape::carriedOut();
    }
    //- What the particles that entered through injection {} brought in since the start
    particleInjection::broughtIn injected() const
    {
        return injection_ ? injection_->total() : particleInjection::broughtIn();
    }
    //- Heat convected to the particles, all ranks [J] (collective in parallel)
    scalar heatToParticles() const { return report_.totalHeatToParticles(); }
    label nParticles() const { return active_ ? label(sys_->view().nOwned) : 0; }
    //- Particles over all ranks (collective in parallel)
    label nGlobalParticles() const { return returnReduce(nParticles(), sumOp<label>()); }

    //- Heat moved by each particle mechanism since the start [J], all ranks (collective)
    heatBudget budget() const
    {
        return report_.budget(active_ && sys_->settings().conduction);
    }

    //- Particle statistics for bed.dat (collective)
    bedStatistics statistics() const
    {
        return active_ ? report_.statistics(*sys_, values_) : bedStatistics();
    }
};

} // namespace Foam

#endif
