// continuityErrors.H: the volume-averaged continuity residual, d(alpha)/dt + div(alphaPhi),
// reported as OpenFOAM's continuityErrs.H reports div(phi).
// Reads: alpha, alphaPhi, runTime; Writes: cumulativeContErr
{
    volScalarField contErr(fvc::ddt(alpha) + fvc::div(alphaPhi));

    scalar sumLocalContErr = runTime.deltaTValue()*
        mag(contErr)().weightedAverage(mesh.V()).value();

    scalar globalContErr = runTime.deltaTValue()*
        contErr.weightedAverage(mesh.V()).value();
    cumulativeContErr += globalContErr;

    Info<< "time step continuity errors : sum local = " << sumLocalContErr
        << ", global = " << globalContErr
        << ", cumulative = " << cumulativeContErr
        << endl;
}
