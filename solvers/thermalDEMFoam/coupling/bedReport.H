/*---------------------------------------------------------------------------*\
Class
    Foam::bedReport

Description
    The bed statistics of every coupling step: the particle temperatures, bed
    porosity, mean h and Re_p, the heat rates to particles and walls, and the
    running energy balance

        residual = (energy in through the boundaries + heat from walls
                    - heat m c T carried out by particles through escapePatches
                    + heat m c T brought in by injected particles)
                 - (change of fluid energy + change of particle energy)

    of the discrete equations: the boundary fluxes are those of the solved
    energy equation (convective alphaPhi T and diffusive alpha D grad T), the
    fluid energy is sum V alpha rho Cp T. It closes to round-off with the Euler
    time scheme for T, which the energy test uses. Kept at every step; the
    thermalDEMBed function object (functionObjects/) writes them as rows of
    bed.dat, and the progress line shows the relative residual.
\*---------------------------------------------------------------------------*/
#ifndef bedReport_H
#define bedReport_H

#include "fvCFD.H"
#include "OFstream.H"
#include "thermalDEMCloud.H"

namespace Foam
{

class bedReport
:
    public regIOobject
{
    const fvMesh& mesh_;
    scalar rhoCp_;
    scalar energyIn_ = 0;        // through fluid boundaries, cumulative [J]
    scalar wallConvection_ = 0;  // |fluid-wall heat| through wall patches, cumulative [J]
    scalar fluid0_ = 0, particles0_ = 0, wallHeat0_ = 0;
    scalar scale_ = 0;           // largest energy moved so far, the residual's scale [J]
    bool started_ = false;

    // this step's values (the row a write would give)
    struct rowValues
    {
        scalar time = 0, Tmean = 0, Tmin = 0, Tmax = 0, porosity = 0, h = 0, Re = 0;
        scalar conv = 0, wall = 0;      // cumulative heat to particles, from walls [J]
        scalar dFluid = 0, dParticles = 0, residual = 0;
        label nParticles = 0, nEscaped = 0;
        scalar escapedMass = 0;         // carried out through escapePatches [kg]
        scalar escapedHeat = 0;         // m c T carried out through escapePatches [J]
        label nInjected = 0;
        scalar injectedMass = 0;        // brought in by injection {} [kg]
        scalar injectedHeat = 0;        // m c T brought in by injection {} [J]
        vector escapedMomentum = Zero;  // m v carried out through escapePatches [kg m/s]
        vector injectedMomentum = Zero; // m v brought in by injection {} [kg m/s]
    };
    rowValues now_;
    bool hasRow_ = false;
    // the row written last, for the heat rates averaged since then
    mutable scalar lastRowTime_ = 0, lastRowConv_ = 0, lastRowWall_ = 0;

    scalar fluidEnergy(const volScalarField& alpha, const volScalarField& T) const;

public:

    TypeName("thermalDEMBedReport");

    //- The name it is registered under (the function object looks it up)
    static const word objectName;

    bedReport(const fvMesh& mesh, scalar rhoCp);

    //- Add the boundary fluxes of the energy equation just solved (step dt)
    void addBoundaryFluxes
    (
        const surfaceScalarField& alphaPhi,
        const surfaceScalarField& alphaDT,
        const volScalarField& T,
        scalar dt
    );

    //- Take this coupling step's values (the first call: the state at the start time)
    void update(const thermalDEMCloud& cloud, const volScalarField* T);

    //- A step has been taken since the start
    bool hasRow() const { return hasRow_; }

    //- bed.dat's header: the columns and the energies at the start time
    void writeHeader(Ostream& os) const;

    //- This step's row (the heat rates averaged since the row written last)
    void writeRow(Ostream& os) const;

    //- Not written with the fields
    virtual bool writeData(Ostream&) const { return true; }

    //- The end-of-run table: the share of heat each mechanism carried, the share of run
    //  time of the phases that compute them, and advice where one carries under 1 %
    void printBudget(const thermalDEMCloud& cloud, Ostream& os);

    //- Relative energy residual of the last row: residual over the largest energy moved
    //  so far (a run that heats then cools has a net heat in near zero at its end)
    scalar relativeResidual = 0;
};

} // namespace Foam

#endif
