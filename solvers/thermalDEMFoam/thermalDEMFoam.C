/*---------------------------------------------------------------------------*\
Application
    thermalDEMFoam

Description
    Transient incompressible solver for a fluid and a cloud of DEM particles
    that exchange momentum and heat with it (thermal CFD-DEM).

    The fluid is volume-averaged (fluid fraction alpha, interstitial velocity
    U, "model A": the pressure gradient is shared between fluid and particles)
    and solved with PIMPLE; the particles are moved, collided and heated by
    libthermalDEM, N DEM sub-steps per fluid step (demDeltaT or demSubSteps;
    adjustTimeStep rounds the CFD step to whole DEM steps). Without
    constant/thermalDEMProperties there are no particles and the solver is
    pimpleFoam on a static mesh; without 0/T there is no energy equation.

    Derived from OpenFOAM's pimpleFoam and DPMFoam (GPL v3, OpenCFD Ltd.).
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"

#include "thermalDEMCloud.H"
#include "fluidInput.H"
#include "bedReport.H"
#include "runProgress.H"
#include "turbulentPrandtl.H"
#include "stopSignals.H"
#include "writeFailure.H"
#include "keepFreedMemory.H"

int main(int argc, char *argv[])
{
    keepFreedMemory();

    argList::addNote
    (
        "Transient incompressible solver for a fluid and a cloud of DEM particles"
        " exchanging momentum and heat with it (thermal CFD-DEM)."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "initContinuityErrs.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "createFields.H"
    #include "CourantNo.H"
    #include "setInitialCoupledDeltaT.H"

    turbulence->validate();
    stopSignals signals(runTime);   // SIGTERM, SIGINT: write the next step and stop
    bed.update(cloud, Tptr.get());

    Info<< "\nStarting time loop\n" << endl;

    runProgress progress(runTime);

    while (runTime.run())
    {
        signals.poll();
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "setCoupledDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        // Particles -> cells: fluid fraction and exchange coefficients
        cloud.prepare(runTime.deltaTValue());
        #include "stopRun.H"
        alphaf = fvc::interpolate(alpha);
        alphaPhi = alphaf*phi;

        cloud.clock().start(phaseClock::fluid);
        while (pimple.loop())
        {
            #include "UEqn.H"

            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (pimple.turbCorr())
            {
                laminarTransport.correct();
                turbulence->correct();
            }
        }

        #include "TEqn.H"
        cloud.clock().stop();

        // Cells -> particles: the DEM sub-steps
        cloud.evolve(runTime.deltaTValue());
        #include "stopRun.H"
        bed.update(cloud, Tptr.get());

        cloud.clock().start(phaseClock::output);
        if (runTime.writeTime())
        {
            cloud.writeParticles();
        }
        // a failed write (a full disk) stops the run, saying so
        writeOrStop
        (
            runTime, "the fields", [&]() { return runTime.write() || !runTime.writeTime(); }
        );
        cloud.clock().stop();

        #include "reportProgress.H"
    }

    cloud.clock().print(Info);
    cloud.printResources(Info);
    bed.printBudget(cloud, Info);
    Info<< "End\n" << endl;

    return 0;
}
