#include "thermalDEMBed.H"
#include "bedReport.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(thermalDEMBed, 0);
    addToRunTimeSelectionTable(functionObject, thermalDEMBed, dictionary);
}
}


Foam::functionObjects::thermalDEMBed::thermalDEMBed
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, "bed")
{
    read(dict);
}


bool Foam::functionObjects::thermalDEMBed::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    return true;
}


bool Foam::functionObjects::thermalDEMBed::execute()
{
    return true;
}


bool Foam::functionObjects::thermalDEMBed::write()
{
    const bedReport* bed = mesh_.findObject<bedReport>(bedReport::objectName);
    if (!bed || !bed->hasRow()) return true;     // not in thermalDEMFoam's time loop
    if (!filePtr_.valid())
    {
        filePtr_ = createFile(fileName_);        // on first use: -postProcess leaves none
        if (filePtr_.valid()) bed->writeHeader(file());
    }
    if (filePtr_.valid()) bed->writeRow(file());
    return true;
}
