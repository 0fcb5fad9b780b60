// The first CFD step. Reads adjustTimeStep, maxCo, maxDeltaT (createTimeControls.H), CoNum
// (CourantNo.H) and the cloud; writes runTime's deltaT and declares courantDeltaT, the Courant
// step before it is rounded to whole DEM steps (setCoupledDeltaT.H grows it).
// The step is set without Time's adjustment to write times (adjustableRunTime would change
// it off whole DEM steps): a write falls on the step nearest its time.
// Without particles: pimpleFoam's setInitialDeltaT.H. A fixed step whose Courant number at
// the start is above maxCo (controlDict, default 1) is warned about, not refused (PIMPLE's
// outer correctors may carry it).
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
if (!adjustTimeStep && CoNum > maxCo)
{
    WarningInFunction
        << "the Courant number of the first step is " << CoNum << " (deltaT "
        << runTime.deltaTValue() << " s), above maxCo " << maxCo
        << " (system/controlDict; default 1)" << nl
        << "    The fluid solution is likely inaccurate or diverges: use deltaT <= "
        << maxCo/CoNum*runTime.deltaTValue() << " s, or adjustTimeStep yes with maxCo"
        << nl << endl;
}
