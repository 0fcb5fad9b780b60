/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::thermalDEMBed

Description
    Writes the bed statistics that thermalDEMFoam keeps (coupling/bedReport) to
    postProcessing/<name>/<startTime>/bed.dat, a row per write: the particle
    temperatures, bed porosity, mean h and Re_p, the heat rates to particles and
    walls (averaged since the last row) and the running energy balance. The
    balance is kept at every step whether or not this function object runs, so
    the rows' cumulative columns do not depend on writeInterval.

    functions
    {
        thermalDEM                      // the name: postProcessing/thermalDEM/
        {
            type            thermalDEMBed;
            writeControl    timeStep;   // or writeTime, adjustableRunTime, ...
            writeInterval   1;
            // timeStart 5; timeEnd 10; writePrecision 10;
        }
    }

    Built into the solver (no libs entry); outside thermalDEMFoam's time loop
    (e.g. -postProcess) it has nothing to write and writes nothing.
\*---------------------------------------------------------------------------*/
#ifndef functionObjects_thermalDEMBed_H
#define functionObjects_thermalDEMBed_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"

namespace Foam
{
namespace functionObjects
{

class thermalDEMBed
:
    public fvMeshFunctionObject,
    public writeFile
{
public:

    TypeName("thermalDEMBed");

    thermalDEMBed(const word& name, const Time& runTime, const dictionary& dict);

    virtual bool read(const dictionary& dict);
    virtual bool execute();
    virtual bool write();
};

} // namespace functionObjects
} // namespace Foam

#endif
