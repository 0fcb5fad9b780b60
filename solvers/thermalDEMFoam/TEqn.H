// TEqn.H: fluid energy, in alpha rho Cp T, with the particles' convective exchange as an
// implicit sink and an explicit source (seed eq. 15):
//     d(alpha T)/dt + div(alphaPhi T) - div(alphaf D grad T) = (KTTp - KT T)/(rho Cp)
// D = kappa/(rho Cp) + nut/Prt.
// Reads:  T, alpha, alphaf, alphaPhi, turbulence, cloud.KT(), cloud.KTTp(), fluid, Prt
// Writes: T; adds the boundary fluxes of this equation to bed (the energy balance)
if (Tptr.valid())
{
    volScalarField& T = Tptr.ref();
    const surfaceScalarField alphaDT
    (
        "alphaDT",
        alphaf*fvc::interpolate
        (
            dimensionedScalar("D", dimViscosity, fluid.kappa/(fluid.rho*fluid.Cp))
          + turbulence->nut()/Prt
        )
    );
    const dimensionedScalar rhoCp("rhoCp", dimEnergy/dimVolume/dimTemperature,
        fluid.rho*fluid.Cp);

    fvScalarMatrix TEqn
    (
        fvm::ddt(alpha, T) + fvm::div(alphaPhi, T) - fvm::laplacian(alphaDT, T)
     ==
        cloud.KTTp()/rhoCp - fvm::Sp(cloud.KT()/rhoCp, T)
      + fvOptions(T)
    );
    TEqn.relax();
    fvOptions.constrain(TEqn);
    TEqn.solve();
    fvOptions.correct(T);

    bed.addBoundaryFluxes(alphaPhi, alphaDT, T, runTime.deltaTValue());
}
