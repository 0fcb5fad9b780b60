// pEqn.H: pressure corrector with the fluid fraction in continuity,
//     d(alpha)/dt + div(alphaf phi) = 0
// Reads:  tUEqn/UEqn (from UEqn.H), U, phi, p, alpha, alphaf, pRefCell, pRefValue, fvOptions
// Writes: p, phi, alphaPhi (conservative fluxes), U (corrected: cellVelocity.H)

volScalarField rAU(1.0/UEqn.A());
surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));
volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
surfaceScalarField phiHbyA
(
    "phiHbyA",
    fvc::flux(HbyA)
  + alphaf*rAUf*fvc::ddtCorr(U, phi)
);

if (p.needReference())
{
    adjustPhi(phiHbyA, U, p);
}

if (pimple.nCorrPISO() <= 1)
{
    tUEqn.clear();
}

// Update the pressure BCs to ensure flux consistency
constrainPressure(p, U, phiHbyA, surfaceScalarField(alphaf*rAUf));

while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(alphaf*alphaf*rAUf, p)
     ==
        fvc::ddt(alpha) + fvc::div(alphaf*phiHbyA)
    );

    pEqn.setReference(pRefCell, pRefValue);

    pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux()/alphaf;
        alphaPhi = alphaf*phi;
    }
}

#include "continuityErrors.H"

p.relax();

#include "cellVelocity.H"
U.correctBoundaryConditions();
fvOptions.correct(U);
