// The CFD step of the next time step. Reads adjustTimeStep, maxCo, maxDeltaT
// (readTimeControls.H), CoNum (CourantNo.H), the cloud and courantDeltaT; writes runTime's
// deltaT and courantDeltaT. The step is set without Time's adjustment to write times
// (adjustableRunTime would move it off whole DEM steps): a write falls on the step nearest its
// time. Without particles: pimpleFoam's setDeltaT.H.
if (!cloud.active())
{
    #include "setDeltaT.H"
}
else if (adjustTimeStep)
{
    // pimpleFoam's Courant step (at most 1.2x the last), grown from the step before rounding
    // to whole DEM steps so that rounding down does not hold it back; never above maxCo
    const scalar maxDeltaTFact = maxCo/(CoNum + SMALL);
    courantDeltaT = min
    (
        maxDeltaTFact*runTime.deltaTValue(),
        min(1.0 + 0.1*maxDeltaTFact, 1.2)*courantDeltaT
    );
    runTime.setDeltaT(cloud.chooseDeltaT(courantDeltaT, maxDeltaT), false);
    Info<< "deltaT = " << runTime.deltaTValue() << endl;
}
