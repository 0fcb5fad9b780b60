/*---------------------------------------------------------------------------*\
Class
    Foam::registeredCloud

Description
    The particles as OpenFOAM's lagrangian function objects look for them: a
    cloud of the case's cloudName in the mesh's registry that is also a
    kinematicCloud. It holds no particles of its own; it reads the DEM's
    arrays when asked, so it is in step with them at every write.

      cloudInfo  looks up a kinematicCloud by name: parcel count, mass,
                 Dmax, D10, D32 (every particle is one parcel)
      vtkCloud   looks up a cloud by name and asks it for its fields
                 (writeObjects): position, U, omega, d, T, id, as written in
                 <time>/lagrangian/<cloudName>/ (cloudIO)

    The kinematicCloud's cell fields: theta and alpha are the particle volume
    fraction 1 - alpha of the coupling; rhoEff and vDotSweep are summed over the
    particles whose centre is in the cell.
\*---------------------------------------------------------------------------*/
#ifndef registeredCloud_H
#define registeredCloud_H

#include "cloud.H"
#include "kinematicCloud.H"
#include "volFields.H"

#include "thermalDEM/dem/system.hpp"

#include <vector>

namespace Foam
{

class registeredCloud
:
    public cloud,
    public kinematicCloud
{
    const volScalarField& alpha_;       // fluid fraction of the coupling
    const volVectorField& U_;           // fluid velocity
    const thermalDEM::System& sys_;
    const std::vector<long>& cell_;     // cell of each owned particle, -1: none

    //- A cell field named <cloud>:<name> of dimensions dims, zero
    tmp<volScalarField> cellField(const word& name, const dimensionSet& dims) const;

public:

    TypeName("registeredCloud");

    registeredCloud
    (
        const word& cloudName,
        const volScalarField& alpha,
        const volVectorField& U,
        const thermalDEM::System& sys,
        const std::vector<long>& cell
    );

    // cloud
    virtual label nParcels() const;
    virtual void writeObjects(objectRegistry& obr) const;

    // kinematicCloud: on this rank, except Dij and Dmax (all ranks, as KinematicCloud's)
    virtual scalar massInSystem() const;
    virtual vector linearMomentumOfSystem() const;
    virtual scalar linearKineticEnergyOfSystem() const;
    virtual scalar Dij(const label i, const label j) const;
    virtual scalar Dmax() const;
    virtual const tmp<volScalarField> vDotSweep() const;
    virtual const tmp<volScalarField> theta() const;
    virtual const tmp<volScalarField> alpha() const;
    virtual const tmp<volScalarField> rhoEff() const;
};

} // namespace Foam

#endif
