// reportProgress.H: one line per coupling step (runProgress.H): simulated time and share
// done, this step's wall time, the time left, the energy residual; OpenFOAM's execution-time
// line as pimpleFoam prints it.
// Reads: runTime, progress, cloud, bed, Tptr.  Writes: progress (its window of steps)
{
    runTime.printExecutionTime(Info);
    if (cloud.active())
    {
        progress.print(Info, Tptr.valid(), bed.relativeResidual);
    }
}
