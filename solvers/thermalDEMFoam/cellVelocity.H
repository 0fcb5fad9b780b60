// cellVelocity.H: the cell velocity after the pressure solve (included by pEqn.H)
// Reads:  HbyA, rAU, p, alpha, alphaPhi (the corrected fluxes), phi, cloud.active(),
//         PIMPLE's edgeVelocityFromFluxes (system/fvSolution; default no)
// Writes: U (pEqn.H then corrects its boundary values)
//
// U = HbyA - rAU alpha grad(p) is the momentum balance's own cell velocity. Across a jump of
// alpha (a bed's edge, an inlet below a bed) the cell's grad(p) averages the steep gradient
// on the bed's side with the flat one beside it, and U is tens of per cent off what the
// (right) face fluxes carry, in the two cells beside the jump and in their neighbours. With
// edgeVelocityFromFluxes, U there is replaced, in its component across the jump, by the
// velocity the face fluxes carry, alpha U = reconstruct(alphaPhi); elsewhere it is the
// momentum balance's, bit for bit. Off by default: it slows and loosens a settling bed
// (solvers/thermalDEMFoam/README.md). Without a cloud: pimpleFoam's line.

const bool edgeVelocityFromFluxes =
    cloud.active() && pimple.dict().getOrDefault<Switch>("edgeVelocityFromFluxes", false);

if (!edgeVelocityFromFluxes)
{
    U = HbyA - rAU*alpha*fvc::grad(p);
}
else
{
    // Jump weight of each face, s = |alpha_N - alpha_P|/alphaJump (at most 1), and the cell's
    // share of the faces' directions, N = sum s n n. A boundary face counts where fluid
    // crosses it (an inlet below a bed), not at a closed wall or bottom.
    const scalar alphaJump = 0.1;
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const surfaceVectorField nf(mesh.Sf()/mesh.magSf());

    volSymmTensorField N0
    (
        IOobject("alphaJumpDirections", runTime.timeName(), mesh),
        mesh,
        dimensionedSymmTensor(dimless, Zero)
    );
    symmTensorField& N0c = N0.primitiveFieldRef();
    forAll(nei, facei)
    {
        const scalar s = min(1.0, mag(alpha[nei[facei]] - alpha[own[facei]])/alphaJump);
        const symmTensor snn(s*sqr(nf[facei]));
        N0c[own[facei]] += snn;
        N0c[nei[facei]] += snn;
    }
    forAll(alpha.boundaryField(), patchi)
    {
        const fvPatchScalarField& alphap = alpha.boundaryField()[patchi];
        const labelUList& cells = alphap.patch().faceCells();
        const scalarField alphaN
        (
            alphap.coupled() ? alphap.patchNeighbourField()() : scalarField(alphap)
        );
        const scalarField& phip = phi.boundaryField()[patchi];
        const vectorField& np = nf.boundaryField()[patchi];
        forAll(cells, i)
        {
            if (alphap.coupled() || mag(phip[i]) > 0)
            {
                const scalar s = min(1.0, mag(alphaN[i] - alpha[cells[i]])/alphaJump);
                N0c[cells[i]] += s*sqr(np[i]);
            }
        }
    }
    N0.correctBoundaryConditions();

    // ... summed with the neighbours' (grad(p) of a jump's neighbour still reaches it), and
    // scaled to a trace of at most 1: the blend P, nn across a plane jump
    volSymmTensorField P(N0);
    symmTensorField& Pc = P.primitiveFieldRef();
    forAll(nei, facei)
    {
        Pc[own[facei]] += N0c[nei[facei]];
        Pc[nei[facei]] += N0c[own[facei]];
    }
    forAll(N0.boundaryField(), patchi)
    {
        const fvPatchSymmTensorField& N0p = N0.boundaryField()[patchi];
        if (N0p.coupled())
        {
            const labelUList& cells = N0p.patch().faceCells();
            const symmTensorField N0N(N0p.patchNeighbourField());
            forAll(cells, i)
            {
                Pc[cells[i]] += N0N[i];
            }
        }
    }
    forAll(Pc, celli)
    {
        Pc[celli] /= max(1.0, tr(Pc[celli]));
    }

    const volVectorField Umomentum(HbyA - rAU*alpha*fvc::grad(p));
    const volVectorField Uflux(fvc::reconstruct(alphaPhi)/alpha);
    U = Umomentum + (P & (Uflux - Umomentum));
}
