/*---------------------------------------------------------------------------*\
Application
    thermalDEMFoam

Description
    Transient incompressible solver for a fluid carrying a cloud of DEM
    particles, PIMPLE pressure-velocity coupling.

    Stage 1 (this version): the fluid side only, pimpleFoam's algorithm on a
    static mesh, built by this project against Debian's OpenFOAM v1912. With
    no particles it reproduces pimpleFoam; the cloud step, the fluid fraction
    and the exchange source terms arrive with the coupled solver.

    Derived from OpenFOAM's pimpleFoam (GPL v3, OpenCFD Ltd.).
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient incompressible solver for a fluid and a cloud of DEM particles"
        " (thermalDEMFoam)."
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
    #include "setInitialDeltaT.H"

    turbulence->validate();

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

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

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}
