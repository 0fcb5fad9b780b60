#include "cloudSettings.H"
#include "vectorConversion.H"
#include "propertiesKeywords.H"

#include "thermalDEM/dem/sizeDistribution.hpp"

#include <sstream>

namespace
{

using namespace Foam;

thermalDEM::MaterialTable readMaterials(const dictionary& d)
{
    // in the order written
    thermalDEM::MaterialTable mats;
    const dictionary& matDict = d.subDict("materials");
    for (const entry& e : matDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(matDict)
                << "materials entry " << e.keyword() << " is not a dictionary; expected "
                << e.keyword() << " { E; nu; rho; e; mu; lambda; Cp; }" << nl << exit(FatalIOError);
        }
        checkKeywords(e.dict(), propertiesKeywords::material());
        keywordReader m(e.dict(), propertiesKeywords::material());
        thermalDEM::Material mat;
        mat.name = e.keyword();
        mat.E = m.get<scalar>("E");
        mat.Ereal = m.get<scalar>("Ereal");
        mat.nu = m.get<scalar>("nu");
        mat.rho = m.get<scalar>("rho");
        mat.e = m.get<scalar>("e");
        mat.mu = m.get<scalar>("mu");
        mat.muRoll = m.get<scalar>("muRoll");
        mat.lambda = m.get<scalar>("lambda");
        mat.cp = m.get<scalar>("Cp");
        mats.add(mat);
        Info<< "thermalDEM: material " << e.keyword() << ": " << m.str().c_str() << nl;
    }
    if (mats.size() == 0)
    {
        FatalIOErrorInFunction(matDict)
            << "no material defined in materials { <name> { E; nu; rho; e; mu; lambda; Cp; } }"
            << nl << exit(FatalIOError);
    }
    return mats;
}


thermalDEM::DEMSettings readDEMSettings(const dictionary& d, scalar dt, const vector& g)
{
    keywordReader r(d, propertiesKeywords::topLevel());
    thermalDEM::DEMSettings s;
    s.dt = dt;
    s.gravity = toVec3(g);
    s.skin = r.get<scalar>("skin");
    s.rollingFriction = r.get<bool>("rollingFriction");
    s.conduction = r.get<bool>("conduction");
    s.conductionCorrection = selectModel
    (
        d, "conductionCorrection", thermalDEM::conductionCorrections(),
        r.deflt("conductionCorrection")
    ).name;
    s.temperatureIntegrator = selectModel
    (
        d, "temperatureIntegrator", thermalDEM::temperatureIntegrators(),
        r.deflt("temperatureIntegrator")
    ).name;
    s.frictionalHeating = r.get<bool>("frictionalHeating");
    s.impactHeating = r.get<bool>("impactHeating");
    s.maxImpactSpeed = r.get<scalar>("maxImpactSpeed");
    s.allowUnstableTimeStep = r.get<bool>("allowUnstableTimeStep");
    s.maxInitialOverlap = r.get<scalar>("maxInitialOverlap");
    Info<< "thermalDEM: DEM settings: " << r.str().c_str() << nl;
    return s;
}


// Every keyword of the file and its sub-dictionaries known, before any is read: a misspelt
// optional keyword would otherwise be silently replaced by its default
void checkAllKeywords(const dictionary& d)
{
    using namespace thermalDEM;
    using namespace thermalDEM::exchange;
    // <Model>Coeffs of every model (selectModel refuses those of a model not selected)
    wordList coeffs;
    auto add = [&coeffs](const std::vector<std::string>& names)
    {
        for (const std::string& n : names) coeffs.append(word(n + "Coeffs"));
    };
    add(dragModels().toc());
    add(convectionLaws().toc());
    add(cellMappings().toc());
    add(particleVoidFractions().toc());
    add(conductionCorrections().toc());
    add(temperatureIntegrators().toc());
    checkKeywords(d, propertiesKeywords::topLevel(), coeffs);

    // particles {}: one kind's keywords, or one sub-dictionary per kind (and frozen)
    wordList sizeCoeffs;
    for (const std::string& n : thermalDEM::sizeDistributions().toc())
    {
        sizeCoeffs.append(word(n + "Coeffs"));
    }
    auto checkKind = [&](const dictionary& kd)
    {
        checkKeywords(kd, propertiesKeywords::particles(), sizeCoeffs);
        if (kd.found("fill")) checkKeywords(kd.subDict("fill"), propertiesKeywords::fill());
    };
    const dictionary& pd = d.subDict("particles");
    if (pd.found("material"))
    {
        checkKind(pd);
    }
    else
    {
        for (const entry& e : pd)
        {
            if (e.isDict()) checkKind(e.dict());
            else if (e.keyword() != "frozen")
            {
                FatalIOErrorInFunction(pd)
                    << "particles entry " << e.keyword() << " is neither a kind's"
                    << " sub-dictionary nor frozen; expected the keywords of one kind"
                    << " (material, d, T, fill ...) or { <kind> { material ...; } ... }" << nl
                    << exit(FatalIOError);
            }
            if (e.isDict() && e.dict().found("frozen"))
            {
                FatalIOErrorInFunction(e.dict())
                    << "frozen is given in the kind " << e.keyword() << "; it is of all the"
                    << " particles: write it in particles {} itself" << nl << exit(FatalIOError);
            }
        }
    }
    const dictionary& wd = d.subDict("walls");
    for (const entry& e : wd)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(wd)
                << "walls entry " << e.keyword() << " is not a dictionary; expected "
                << e.keyword() << " { material <name>; rigid yes; thermal adiabatic; }" << nl
                << exit(FatalIOError);
        }
        checkKeywords(e.dict(), propertiesKeywords::wall());
    }
}


// demDeltaT <number> | demDeltaT auto | demSubSteps N: exactly one of the two keywords
Foam::demStepInput readDEMStep(const dictionary& d)
{
    demStepInput in;
    const bool hasDt = d.found("demDeltaT"), hasN = d.found("demSubSteps");
    if (hasDt == hasN)
    {
        FatalIOErrorInFunction(d)
            << (hasDt ? "both demDeltaT and demSubSteps given" : "neither demDeltaT nor demSubSteps given")
            << "; give exactly one: demDeltaT <step [s]> | demDeltaT auto | demSubSteps <N>"
            << nl << exit(FatalIOError);
    }
    if (hasN)
    {
        in.subSteps = d.get<label>("demSubSteps");
        if (in.subSteps < 1)
        {
            FatalIOErrorInFunction(d)
                << "demSubSteps " << in.subSteps << " is not valid; expected a whole number >= 1"
                << nl << exit(FatalIOError);
        }
        return in;
    }
    ITstream& is = d.lookup("demDeltaT");
    const token t(is);
    if (t.isWord() && t.wordToken() == "auto")
    {
        in.automatic = true;
        return in;
    }
    if (t.isNumber()) in.demDeltaT = t.number();
    if (!(t.isNumber() && in.demDeltaT > 0))
    {
        FatalIOErrorInFunction(d)
            << "demDeltaT " << t << " is not valid; expected a time step > 0 [s] or auto"
            << nl << exit(FatalIOError);
    }
    return in;
}

} // namespace


Foam::cloudSettings Foam::readCloudSettings(const dictionary& d, const vector& g)
{
    using namespace thermalDEM::exchange;
    cloudSettings s;
    checkAllKeywords(d);
    keywordReader r(d, propertiesKeywords::topLevel());

    s.cloudName = r.get<word>("cloudName");
    s.demStep = readDEMStep(d);
    if (s.demStep.subSteps > 0) r.add("demSubSteps", s.demStep.subSteps, true);
    else if (s.demStep.automatic) r.add("demDeltaT", word("auto"), true);
    else r.add("demDeltaT", s.demStep.demDeltaT, true);
    s.alphaMin = r.get<scalar>("alphaMin");
    s.collectiveResponse = r.get<bool>("collectiveResponse");
    s.allowUnstableCoupling = r.get<bool>("allowUnstableCoupling");
    // frozen: particles held where they are (a fixed porous bed); exchange still computed
    {
        keywordReader p(d.subDict("particles"), propertiesKeywords::particles());
        s.frozen = p.get<bool>("frozen");
        r.add("particles.frozen", s.frozen, d.subDict("particles").found("frozen"));
    }

    const auto drag = selectModel(d, "dragModel", dragModels());
    s.exchange.drag = drag.value(drag.coeffs);
    s.exchange.nusselt =
        selectModel(d, "convectionModel", convectionLaws(), r.deflt("convectionModel")).value;
    {
        const auto m = selectModel(d, "cellVoidFraction", cellMappings(), r.deflt("cellVoidFraction"));
        s.mapping = m.value;
        s.mappingName = m.name;
    }
    const auto own =
        selectModel(d, "particleVoidFraction", particleVoidFractions(), r.deflt("particleVoidFraction"));
    s.particleVoidFraction.REV = own.value == ParticleVoidFraction::REV;
    if (s.particleVoidFraction.REV)
    {
        s.particleVoidFraction.radius = assign(REVCoeffs::fields(), own.coeffs).radius;
    }
    Info<< "thermalDEM: coupling settings: " << r.str().c_str() << nl;

    s.materials = readMaterials(d);
    s.dem = readDEMSettings(d, s.demStep.demDeltaT, g);
    return s;
}


void Foam::refuseOtherCoeffs
(
    const dictionary& dict,
    const word& key,
    const word& chosen,
    const std::vector<std::string>& models
)
{
    for (const std::string& other : models)
    {
        const word otherCoeffs = other + "Coeffs";
        if (other != chosen && dict.found(otherCoeffs))
        {
            FatalIOErrorInFunction(dict)
                << otherCoeffs << " is given but " << key << " is " << chosen
                << ": its coefficients would be ignored" << nl
                << "    Remove " << otherCoeffs << " or set " << key << " " << other << nl
                << exit(FatalIOError);
        }
    }
}
