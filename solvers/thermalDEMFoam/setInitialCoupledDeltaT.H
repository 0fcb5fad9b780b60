// The first CFD step. Reads adjustTimeStep, maxCo, maxDeltaT (createTimeControls.H), CoNum
// (CourantNo.H) and the cloud; writes runTime's deltaT and declares courantDeltaT, the Courant
// step before it is rounded to whole DEM steps (setCoupledDeltaT.H grows it).
// The step is set without Time's adjustment to write times (adjustableRunTime would change
// it off whole DEM steps): a write falls on the step nearest its time.
// Without particles: pimpleFoam's setInitialDeltaT.H.
scalar courantDeltaT = runTime.deltaTValue();
if (!cloud.active())
{
    #include "setInitialDeltaT.H"
}
else if (adjustTimeStep)
{
    if (CoNum > SMALL) courantDeltaT = min(maxCo*courantDeltaT/CoNum, courantDeltaT);
    runTime.setDeltaT(cloud.chooseDeltaT(courantDeltaT, maxDeltaT), false);
}
