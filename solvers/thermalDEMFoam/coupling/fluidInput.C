#include "fluidInput.H"
#include "propertiesKeywords.H"
#include "processorFvPatch.H"

#include "thermalDEM/dem/inputValidation.hpp"

#include <cmath>

namespace
{

using namespace Foam;

void requirePositive
(
    const dictionary& dict, const word& key, scalar value, const char* unit,
    const char* note = ""
)
{
    if (!(std::isfinite(value) && value > 0))
    {
        FatalIOErrorInFunction(dict)
            << key << " " << value << " is not valid; expected a finite value > 0 "
            << unit << note << nl << exit(FatalIOError);
    }
}

} // namespace


Foam::carrierFluid Foam::readCarrierFluid
(
    const singlePhaseTransportModel& transport,
    const fvMesh& mesh,
    bool withEnergy
)
{
    carrierFluid fluid;
    // the viscosity model's field (Newtonian: the keyword nu), its smallest value on any rank
    const tmp<volScalarField> tnu = transport.nu();
    const scalar nuMin = gMin(tnu().primitiveField());
    requirePositive(transport, "nu", nuMin, "[m2/s]", " (the viscosity model's smallest value)");
    fluid.nu = tnu().weightedAverage(mesh.V()).value();

    if (withEnergy)
    {
        fluid.rho = transport.get<scalar>("rho");
        fluid.Cp = transport.get<scalar>("Cp");
        fluid.kappa = transport.get<scalar>("kappa");
        requirePositive(transport, "rho", fluid.rho, "[kg/m3]");
        requirePositive(transport, "Cp", fluid.Cp, "[J/(kg K)]");
        requirePositive(transport, "kappa", fluid.kappa, "[W/(m K)]");
    }
    else
    {
        fluid.rho = transport.getOrDefault<scalar>("rho", 1);
        requirePositive(transport, "rho", fluid.rho, "[kg/m3]");
    }
    return fluid;
}


void Foam::checkFluidTemperature(const volScalarField& T)
{
    auto check = [&T](const scalarField& f, const word& where)
    {
        const scalar lowest = gMin(f), highest = gMax(f);
        const bool low = !(std::isfinite(lowest) && lowest > 0);
        if (low || !(highest <= thermalDEM::maxTemperature))
        {
            FatalErrorInFunction
                << T.objectPath() << ": " << where << " holds T " << (low ? lowest : highest)
                << ", not valid; expected a finite temperature > 0 [K] and at most "
                << thermalDEM::maxTemperature << " K" << nl << exit(FatalError);
        }
    };
    check(T.primitiveField(), "internalField");
    auto warnLow = [&T](const scalarField& f, const word& where)
    {
        const scalar lowest = gMin(f);
        if (!(lowest < lowTemperature)) return;
        WarningInFunction
            << T.objectPath() << ": " << where << " holds T " << lowest << " K, below "
            << lowTemperature << " K: temperatures are in kelvin (" << lowest << " C would be "
            << lowest + 273.15 << " K)" << nl << "    A cryogenic fluid is valid: the run goes on"
            << endl;
    };
    warnLow(T.primitiveField(), "internalField");
    // the patches every rank has (gMin/gMax are collective; processor patches, which differ
    // from rank to rank, hold the neighbours' cell values, checked as theirs)
    forAll(T.boundaryField(), patchi)
    {
        const fvPatch& p = T.boundaryField()[patchi].patch();
        if (isA<processorFvPatch>(p)) continue;
        check(T.boundaryField()[patchi], "patch " + p.name());
        warnLow(T.boundaryField()[patchi], "patch " + p.name());
    }
}
