/*---------------------------------------------------------------------------*\
Class
    Foam::bedReport

Description
    postProcessing/thermalDEM/<startTime>/bed.dat: one row per coupling step with
    the particle temperatures, bed porosity, mean h and Re_p, the heat rates to
    particles and walls, and the running energy balance

        residual = (energy in through the boundaries + heat from walls)
                 - (change of fluid energy + change of particle energy)

    of the discrete equations: the boundary fluxes are those of the solved
    energy equation (convective alphaPhi T and diffusive alpha D grad T), the
    fluid energy is sum V alpha rho Cp T. It closes to round-off with the Euler
    time scheme for T, which the energy test uses.
\*---------------------------------------------------------------------------*/
#ifndef bedReport_H
#define bedReport_H

#include "fvCFD.H"
#include "OFstream.H"
#include "thermalDEMCloud.H"

namespace Foam
{

class bedReport
{
    const fvMesh& mesh_;
    autoPtr<OFstream> os_;
    scalar rhoCp_;
    scalar energyIn_ = 0;        // through fluid boundaries, cumulative [J]
    scalar wallConvection_ = 0;  // |fluid-wall heat| through wall patches, cumulative [J]
    scalar fluid0_ = 0, particles0_ = 0, wallHeat0_ = 0;
    scalar lastConv_ = 0, lastWall_ = 0;   // cumulative heats at the last row [J]
    scalar scale_ = 0;           // largest energy moved so far, the residual's scale [J]
    bool started_ = false;

    scalar fluidEnergy(const volScalarField& alpha, const volScalarField& T) const;

public:

    bedReport(const fvMesh& mesh, scalar rhoCp);

    //- Add the boundary fluxes of the energy equation just solved (step dt)
    void addBoundaryFluxes
    (
        const surfaceScalarField& alphaPhi,
        const surfaceScalarField& alphaDT,
        const volScalarField& T,
        scalar dt
    );

    //- Write this coupling step's row
    void write(const thermalDEMCloud& cloud, const volScalarField* T, scalar dt);

    //- The end-of-run table: the share of heat each mechanism carried, the share of run
    //  time of the phases that compute them, and advice where one carries under 1 %
    void printBudget(const thermalDEMCloud& cloud, Ostream& os);

    //- Relative energy residual of the last row: residual over the largest energy moved
    //  so far (a run that heats then cools has a net heat in near zero at its end)
    scalar relativeResidual = 0;
};

} // namespace Foam

#endif
