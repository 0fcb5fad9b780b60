#include "cloudSettings.H"
#include "vectorConversion.H"

#include <sstream>

namespace
{

using namespace Foam;

// Reads optional keywords with their defaults, and keeps "key value" for the log, marking
// the values the file did not give; the default of each keyword is written only here.
class loggedReader
{
    const dictionary& dict_;
    std::ostringstream log_;

public:

    explicit loggedReader(const dictionary& dict) : dict_(dict) {}

    template<class T>
    T get(const word& key, const T& deflt)
    {
        const bool given = dict_.found(key);
        const T value = dict_.getOrDefault<T>(key, deflt);
        add(key, value, given);
        return value;
    }

    template<class T>
    T get(const word& key)
    {
        const T value = dict_.get<T>(key);
        add(key, value, true);
        return value;
    }

    template<class T>
    void add(const word& key, const T& value, bool given)
    {
        if (log_.tellp() > 0) log_ << ", ";
        std::ostringstream v;
        if constexpr (std::is_same_v<T, bool>) v << (value ? "yes" : "no");
        else v << value;
        log_ << key << ' ' << v.str() << (given ? "" : " (default)");
    }

    std::string str() const { return log_.str(); }
};


thermalDEM::MaterialTable readMaterials(const dictionary& d)
{
    // in the order written
    thermalDEM::MaterialTable mats;
    const dictionary& matDict = d.subDict("materials");
    for (const entry& e : matDict)
    {
        if (!e.isDict()) continue;
        loggedReader m(e.dict());
        thermalDEM::Material mat;
        mat.name = e.keyword();
        mat.E = m.get<scalar>("E");
        mat.Ereal = m.get<scalar>("Ereal", 0);
        mat.nu = m.get<scalar>("nu");
        mat.rho = m.get<scalar>("rho");
        mat.e = m.get<scalar>("e");
        mat.mu = m.get<scalar>("mu");
        mat.muRoll = m.get<scalar>("muRoll", 0);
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
    loggedReader r(d);
    thermalDEM::DEMSettings s;
    s.dt = dt;
    s.gravity = toVec3(g);
    s.skin = r.get<scalar>("skin", 0);
    s.rollingFriction = r.get<bool>("rollingFriction", false);
    s.conduction = r.get<bool>("conduction", true);
    s.conductionCorrection =
        selectModel(d, "conductionCorrection", thermalDEM::conductionCorrections(), "none").name;
    s.temperatureIntegrator = selectModel
    (
        d, "temperatureIntegrator", thermalDEM::temperatureIntegrators(), "exponential"
    ).name;
    s.frictionalHeating = r.get<bool>("frictionalHeating", false);
    s.impactHeating = r.get<bool>("impactHeating", false);
    s.maxImpactSpeed = r.get<scalar>("maxImpactSpeed", 0);
    s.allowUnstableTimeStep = r.get<bool>("allowUnstableTimeStep", false);
    Info<< "thermalDEM: DEM settings: " << r.str().c_str() << nl;
    return s;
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
    loggedReader r(d);

    s.cloudName = r.get<word>("cloudName", "thermalDEMCloud");
    s.demStep = readDEMStep(d);
    if (s.demStep.subSteps > 0) r.add("demSubSteps", s.demStep.subSteps, true);
    else if (s.demStep.automatic) r.add("demDeltaT", word("auto"), true);
    else r.add("demDeltaT", s.demStep.demDeltaT, true);
    s.alphaMin = r.get<scalar>("alphaMin", 0.2);
    s.collectiveResponse = r.get<bool>("collectiveResponse", true);
    s.allowUnstableCoupling = r.get<bool>("allowUnstableCoupling", false);
    // frozen: particles held where they are (a fixed porous bed); exchange still computed
    {
        const dictionary& pd = d.subDict("particles");
        s.frozen = pd.getOrDefault<bool>("frozen", false);
        r.add("particles.frozen", s.frozen, pd.found("frozen"));
    }

    const auto drag = selectModel(d, "dragModel", dragModels());
    s.exchange.drag = drag.value(drag.coeffs);
    s.exchange.nusselt =
        selectModel(d, "convectionModel", convectionLaws(), defaultConvectionModel).value;
    s.mapping = selectModel(d, "cellVoidFraction", cellMappings(), "centre").value;
    const auto own = selectModel(d, "particleVoidFraction", particleVoidFractions(), "cell");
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
