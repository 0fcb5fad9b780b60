#include "propertiesKeywords.H"

#include "thermalDEM/common/error.hpp"
#include "thermalDEM/dem/settings.hpp"
#include "thermalDEM/exchange/convection.hpp"

#include <algorithm>
#include <cctype>

namespace
{

std::size_t editDistance(const std::string& a, const std::string& b)
{
    // Levenshtein distance over lower-case letters, one row at a time
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t up = row[j];
            const bool same = std::tolower(a[i - 1]) == std::tolower(b[j - 1]);
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}

} // namespace


const Foam::keywordInfo& Foam::keywordList::operator[](const word& key) const
{
    for (const keywordInfo& k : keys)
    {
        if (k.name == key) return k;
    }
    FatalErrorInFunction
        << "keyword " << key << " is read but not listed for " << dictionary
        << " (propertiesKeywords.C)" << nl << exit(FatalError);
    return keys.front();
}


const Foam::keywordList& Foam::propertiesKeywords::topLevel()
{
    static const keywordList k
    {
        "thermalDEMProperties",
        {
            {"cloudName", "", "thermalDEMCloud", "name of the cloud's folder in <time>/lagrangian"},
            {"demDeltaT", "[s] | auto", "-",
                "DEM time step, or auto (the stability limit); or demSubSteps"},
            {"demSubSteps", "[-]", "-", "DEM steps per CFD step (instead of demDeltaT)"},
            {"alphaMin", "[-]", "0.2", "the run stops below this fluid fraction"},
            {"collectiveResponse", "yes|no", "yes",
                "the fluid follows each cell's collective motion every DEM step"},
            {"allowUnstableCoupling", "yes|no", "no",
                "run on above the coupling limit (a warning)"},
            {"dragModel", "model name", "", "fluid-particle drag law"},
            {"convectionModel", "model name", thermalDEM::exchange::defaultConvectionModel,
                "fluid-particle Nusselt correlation"},
            {"cellVoidFraction", "model name", "centre",
                "how a particle's volume is mapped to the cells"},
            {"particleVoidFraction", "model name", "cell",
                "the void fraction a particle's laws see"},
            {"skin", "[m]", "0", "Verlet skin; 0: 0.4 x the largest radius"},
            {"rollingFriction", "yes|no", "no", "rolling torque where muRoll > 0"},
            {"conduction", "yes|no", "yes",
                "particle-particle and particle-wall contact conduction"},
            {"conductionCorrection", "model name", "none",
                "correction of the Hertz contact radius for conduction"},
            {"temperatureIntegrator", "model name", "exponential", "particle temperature update"},
            {"frictionalHeating", "yes|no", "no", "heat of sliding friction at contacts"},
            {"impactHeating", "yes|no", "no", "heat of the contact damping work"},
            {"maxImpactSpeed", "[m/s]", "0", "impact speed for the time step limit; 0: estimated"},
            {"allowUnstableTimeStep", "yes|no", "no",
                "run on above the DEM step limit (a warning)"},
            {"maxInitialOverlap", "[-]",
                thermalDEM::str(thermalDEM::DEMSettings().maxInitialOverlap),
                "largest overlap / smaller radius of the initial particles (and walls)"},
            {"materials", "dictionary", "",
                "materials { <name> { E; nu; rho; e; mu; lambda; Cp; } }"},
            {"particles", "dictionary", "", "the particles: material, d, T and their positions"},
            {"walls", "dictionary", "", "the DEM walls: one entry per wall patch"},
            {"escapePatches", "(patch names)", "()",
                "open boundaries the particles leave through (removed, counted in bed.dat)"},
            {"injection", "dictionary", "-",
                "particles that enter during the run: one entry per injection"}
        }
    };
    return k;
}


const Foam::keywordList& Foam::propertiesKeywords::material()
{
    static const keywordList k
    {
        "materials.<name>",
        {
            {"E", "[Pa]", "", "Young's modulus used for the contacts (may be softened)"},
            {"Ereal", "[Pa]", "0", "real Young's modulus for the conduction contact radius; 0: E"},
            {"nu", "[-]", "", "Poisson's ratio"},
            {"rho", "[kg/m3]", "", "density"},
            {"e", "[-]", "", "coefficient of restitution"},
            {"mu", "[-]", "", "sliding friction coefficient"},
            {"muRoll", "[-]", "0", "rolling friction coefficient"},
            {"lambda", "[W/(m K)]", "", "thermal conductivity"},
            {"Cp", "[J/(kg K)]", "", "specific heat capacity"}
        }
    };
    return k;
}


const Foam::keywordList& Foam::propertiesKeywords::particles()
{
    static const keywordList k
    {
        "particles",
        {
            {"material", "material name", "", "one of materials {}"},
            {"d", "[m]", "-", "diameter (instead of sizeDistribution)"},
            {"sizeDistribution", "model name", "-", "diameters by number (instead of d)"},
            {"tableCoeffs", "dictionary", "-", "points ((d F) ...) of sizeDistribution table"},
            {"seed", "[-]", "1", "seed of the diameters drawn from sizeDistribution"},
            {"T", "[K]", "", "initial temperature"},
            {"positionsFile", "file name", "-", "constant/<file>: the centres (a vectorField)"},
            {"fill", "dictionary", "-", "random filling of a box (instead of positionsFile)"},
            {"frozen", "yes|no", "no", "particles held in place (a fixed porous bed)"}
        }
    };
    return k;
}


const Foam::keywordList& Foam::propertiesKeywords::fill()
{
    static const keywordList k
    {
        "particles.fill",
        {
            {"min", "[m]", "", "lower corner of the box"},
            {"max", "[m]", "", "upper corner of the box"},
            {"number", "[-]", "", "number of particles, >= 1"},
            {"seed", "[-]", "1", "seed of the random sequence"}
        }
    };
    return k;
}


const Foam::keywordList& Foam::propertiesKeywords::injectionPositions()
{
    static const keywordList k
    {
        "injection.positions",
        {
            {"type", "positions | patch", "", "positions: the centres of a file, at a time"},
            {"kind", "kind name", "", "the particles' kind (material, size, T)"},
            {"positionsFile", "file name", "", "constant/<file>: the centres (a vectorField)"},
            {"time", "[s]", "", "added at the start of the first CFD step from time on"},
            {"U", "[m/s]", "(0 0 0)", "their velocity"},
            {"T", "[K]", "-", "their temperature; none: the kind's"},
            {"seed", "[-]", "1", "seed of the diameters drawn from the kind's sizes"}
        }
    };
    return k;
}


const Foam::keywordList& Foam::propertiesKeywords::injectionPatch()
{
    static const keywordList k
    {
        "injection.patch",
        {
            {"type", "positions | patch", "", "patch: at random on a patch, at a rate"},
            {"kind", "kind name", "", "the particles' kind (material, size, T)"},
            {"patch", "patch name", "", "an open patch of the mesh (not a DEM wall)"},
            {"rate", "[1/s]", "", "particles per second, > 0"},
            {"U", "[m/s]", "(0 0 0)", "their velocity"},
            {"T", "[K]", "-", "their temperature; none: the kind's"},
            {"start", "[s]", "0", "the injection's start time"},
            {"end", "[s]", "-", "its end time, >= start; none: the end of the run"},
            {"seed", "[-]", "1", "seed of the positions and diameters drawn"}
        }
    };
    return k;
}


const Foam::keywordList& Foam::propertiesKeywords::wall()
{
    static const keywordList k
    {
        "walls.<patch>",
        {
            {"material", "material name", "", "one of materials {}"},
            {"rigid", "yes|no", "yes", "the wall does not deform (its modulus is ignored)"},
            {"thermal", "adiabatic | fixedTemperature", "adiabatic",
                "the wall's thermal condition"},
            {"T", "[K]", "-", "wall temperature (thermal fixedTemperature)"},
            {"plane", "yes|no", "no", "the patch's flat sides as planes (else its faces)"}
        }
    };
    return k;
}


Foam::word Foam::nearestKeyword(const word& key, const wordList& candidates)
{
    word best;
    std::size_t bestD = std::string::npos;
    for (const word& c : candidates)
    {
        const std::size_t d = editDistance(key, c);
        if (d < bestD) { bestD = d; best = c; }
    }
    return best;
}


void Foam::checkKeywords
(
    const dictionary& dict,
    const keywordList& valid,
    const wordList& extra
)
{
    wordList names;
    for (const keywordInfo& k : valid.keys) names.append(k.name);
    for (const word& e : extra) if (!names.found(e)) names.append(e);
    for (const entry& e : dict)
    {
        if (names.found(e.keyword())) continue;
        wordList sorted(names);
        Foam::sort(sorted);
        FatalIOErrorInFunction(dict)
            << "Unknown keyword " << e.keyword() << " in " << dict.name().name().c_str()
            << "; did you mean "
            << nearestKeyword(e.keyword(), names) << "?" << nl
            << "    Valid keywords of " << valid.dictionary << " are: " << sorted << nl
            << exit(FatalIOError);
    }
}


void Foam::warnIfNotKelvin(const dictionary& dict, const std::string& what, scalar T)
{
    if (!(T < lowTemperature)) return;
    IOWarningInFunction(dict)
        << what.c_str() << " T " << T << " K is below " << lowTemperature << " K: temperatures"
        << " are in kelvin (" << T << " C would be " << T + 273.15 << " K)" << nl
        << "    A cryogenic bed is valid: the run goes on" << endl;
}
