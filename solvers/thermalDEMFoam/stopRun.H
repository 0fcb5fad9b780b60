// stopRun.H: the cloud asked to stop (runStop): write the state reached, then stop with the
// cloud's message and what was written. A run that has not advanced has nothing new to write.
// Reads: runTime, cloud.  Writes: the fields and particles at the current time.
if (cloud.stopRequested())
{
    std::string written = "Nothing was written (the run had not advanced).";
    if (runTime.timeIndex() > runTime.startTimeIndex())
    {
        Info<< "thermalDEM: stopping; writing time " << runTime.timeName() << nl;
        cloud.writeParticles();
        writeOrStop(runTime, "the fields", [&]() { return runTime.writeNow(); });
        written = "The state at t = " + runTime.timeName() + " was written.";
    }
    cloud.stopRequest().stop(written);
}
