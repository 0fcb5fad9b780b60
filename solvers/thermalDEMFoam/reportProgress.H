// reportProgress.H: one line per coupling step: simulated time, wall time of this step,
// estimated time left; OpenFOAM's execution-time line as pimpleFoam prints it.
// Reads: runTime, clock0, simTime0, cloud
{
    runTime.printExecutionTime(Info);
    if (cloud.active())
    {
        static scalar lastClock = clock0;
        const scalar now = runTime.elapsedClockTime();
        const scalar done = runTime.value() - simTime0;
        const scalar left = runTime.endTime().value() - runTime.value();
        Info<< "thermalDEM: t = " << runTime.timeName() << " s, step " << (now - lastClock)
            << " s wall, about " << (done > 0 ? (now - clock0)*left/done : 0)
            << " s left, energy residual " << bed.relativeResidual << nl << endl;
        lastClock = now;
    }
}
