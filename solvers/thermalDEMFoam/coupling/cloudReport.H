/*---------------------------------------------------------------------------*\
Class
    Foam::cloudReport

Description
    What the cloud tells about itself: the particle statistics of bed.dat,
    the heat each mechanism moved (cumulative), the radiation warning, and
    at the end the peak memory and communication share. bedReport turns
    these into bed.dat rows and the closing budget table. Sums are over the
    ranks (collective in a decomposed run).
\*---------------------------------------------------------------------------*/
#ifndef cloudReport_H
#define cloudReport_H

#include "volFields.H"

#include "thermalDEM/dem/system.hpp"

#include "particleCouplingValues.H"
#include "phaseClock.H"

namespace Foam
{

//- Heat moved by each particle mechanism since the start [J], all ranks: convection
//  |q_i| dt; particle-particle conduction |heat through each contact| (counted by the DEM
//  at every sub-step); particle-wall conduction |change of the walls' heat| per CFD step
struct heatBudget
{
    scalar convection = 0, conduction = 0, wallConduction = 0;
    bool conductionOn = false;
};

//- Particle statistics for bed.dat
struct bedStatistics
{
    scalar Tmean = 0, Tmin = 0, Tmax = 0, porosity = 1, h = 0, Re = 0;
    scalar storedHeat = 0;        // sum m c T [J]
    scalar wallHeat = 0;          // heat from walls by contact conduction, cumulative [J]
};

class cloudReport
{
    scalar heatToParticles_ = 0;      // convection, fluid -> particles [J]
    scalar budgetConvection_ = 0, budgetConduction_ = 0, budgetWall_ = 0;     // [J]
    double wallHeatLast_ = 0;
    bool radiationWarned_ = false;

public:

    //- The sum the exchange adds each particle's convected heat to [J]
    scalar& heatToParticles() { return heatToParticles_; }

    //- Heat convected to the particles, all ranks [J]
    scalar totalHeatToParticles() const
    {
        return returnReduce(heatToParticles_, sumOp<scalar>());
    }

    //- After the DEM sub-steps of a CFD step of dt: the heat each mechanism moved
    void addStep(const thermalDEM::System& sys, scalar dt);

    heatBudget budget(bool conductionOn) const;

    bedStatistics statistics
    (
        const thermalDEM::System& sys,
        const particleCouplingValues& values
    ) const;

    //- Radiation is not modelled (the seed neglects it below 400 C): say so once, when a
    //  particle or the fluid T is above 673.15 K
    void warnRadiation
    (
        const thermalDEM::System& sys,
        const volScalarField* T,
        const Time& time
    );

    //- Peak memory and particles; decomposed runs: per rank, and the communication share
    static void printResources(Ostream& os, label nOwned, const phaseClock& clock);
};

} // namespace Foam

#endif
