// createFields.H
// Reads:  0/p, 0/U, 0/T (optional: no T, no energy equation), constant/g (optional),
//         constant/transportProperties (nu; rho, Cp, kappa with T), constant/turbulenceProperties,
//         constant/thermalDEMProperties (optional: none, no particles), fvOptions (optional)
// Makes:  p, U, phi, Tptr, g, fluid, cloud, alpha (reference to the cloud's fluid fraction),
//         alphaf, alphaPhi, laminarTransport, turbulence, fvOptions

Info<< "Reading field p (kinematic, without the hydrostatic head)\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U (interstitial fluid velocity)\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

#include "createPhi.H"

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

singlePhaseTransportModel laminarTransport(U, phi);

// Energy: solved when 0/T exists
autoPtr<volScalarField> Tptr;
{
    IOobject Tio("T", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE);
    if (Tio.typeHeaderOk<volScalarField>(true))
    {
        Info<< "Reading field T (fluid temperature)\n" << endl;
        Tptr.reset(new volScalarField(Tio, mesh));
        checkFluidTemperature(Tptr());
    }
}

// nu; rho, Cp, kappa with T: each checked > 0 (fluidInput.H)
const thermalDEMCloud::fluidProperties fluid = readCarrierFluid(laminarTransport, mesh, Tptr.valid());
const dimensionedScalar rhoF("rho", dimDensity, fluid.rho);
const scalar Prt = turbulentPrandtl(laminarTransport);

Info<< "Reading g (optional, zero without constant/g)\n" << endl;
uniformDimensionedVectorField g
(
    IOobject("g", runTime.constant(), mesh, IOobject::READ_IF_PRESENT, IOobject::NO_WRITE),
    dimensionedVector(dimAcceleration, Zero)
);

thermalDEMCloud cloud(U, p, Tptr.get(), fluid, g);
#include "stopRun.H"

const volScalarField& alpha = cloud.alpha();
surfaceScalarField alphaf("alphaf", fvc::interpolate(alpha));
surfaceScalarField alphaPhi("alphaPhi", alphaf*phi);

autoPtr<PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>> turbulence
(
    PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>::New
    (
        alpha, U, alphaPhi, phi, laminarTransport
    )
);

#include "createFvOptions.H"

bedReport bed(mesh, fluid.rho*fluid.Cp);
