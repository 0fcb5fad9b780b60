#include "particleKinds.H"
#include "cloudSettings.H"
#include "propertiesKeywords.H"

#include "thermalDEM/common/error.hpp"
#include "thermalDEM/dem/inputValidation.hpp"

#include "Tuple2.H"

#include <cmath>
#include <cstdint>
#include <sstream>

namespace
{

using namespace Foam;

// A value of a kind that the particles divide by or take as a temperature: finite, > 0
scalar positive(const dictionary& kd, keywordReader& r, const word& key, const char* unit)
{
    const scalar v = r.get<scalar>(key);
    if (!(std::isfinite(v) && v > 0))
    {
        FatalIOErrorInFunction(kd)
            << "particles " << key << " " << v << " is not valid; expected a finite value > 0 "
            << unit << nl << exit(FatalIOError);
    }
    return v;
}


// The particles' temperature: > 0 and at most thermalDEM::maxTemperature (a larger value is
// a typing error; no solid is known that hot)
scalar temperature(const dictionary& kd, keywordReader& r)
{
    const scalar T = positive(kd, r, "T", "[K]");
    if (T > thermalDEM::maxTemperature)
    {
        FatalIOErrorInFunction(kd)
            << "particles T " << T << " is not valid; expected a finite value > 0 [K] and at"
            << " most " << thermalDEM::maxTemperature << " K" << nl
            << "    (no solid is known to stay solid above about 4200 K, the highest melting"
            << " points, of refractory carbides)" << nl << exit(FatalIOError);
    }
    warnIfNotKelvin(kd, kd.dictName() == "particles" ? "particles" : "particles " + kd.dictName(), T);
    return T;
}


// d <number>, or sizeDistribution <law> with <law>Coeffs (table: points ((d F) ...))
thermalDEM::SizeDistribution readSize(const dictionary& kd, keywordReader& r)
{
    const bool hasD = kd.found("d"), hasLaw = kd.found("sizeDistribution");
    if (hasD == hasLaw)
    {
        FatalIOErrorInFunction(kd)
            << (hasD ? "both d and sizeDistribution are given" : "neither d nor sizeDistribution"
                " is given") << "; expected exactly one:" << nl
            << "    d 0.002;  or  sizeDistribution normal; normalCoeffs { mean 0.002; sd 2e-4;"
            << " min 0.0015; max 0.0025; }" << nl
            << "    (sizeDistribution is one of " << thermalDEM::sizeDistributions().names().c_str()
            << ")" << nl << exit(FatalIOError);
    }
    try
    {
        if (hasD) return thermalDEM::SizeDistribution::fixed(positive(kd, r, "d", "[m]"));
        const word law = kd.get<word>("sizeDistribution");
        if (law != "table")
        {
            const auto m = selectModel(kd, "sizeDistribution", thermalDEM::sizeDistributions());
            r.add("sizeDistribution", m.name, true);
            return m.value(m.coeffs);
        }
        // table's points are no scalars, so it is read here rather than by selectModel,
        // which refuses the coefficients of a law not chosen for the others
        refuseOtherCoeffs(kd, "sizeDistribution", law, thermalDEM::sizeDistributions().toc());
        const dictionary& td = kd.subDict("tableCoeffs");
        checkKeywords(td, keywordList{"tableCoeffs", {{"points", "((d F) ...)", "", ""}}});
        std::vector<std::pair<double, double>> pts;
        for (const Tuple2<scalar, scalar>& p : td.get<List<Tuple2<scalar, scalar>>>("points"))
        {
            pts.emplace_back(p.first(), p.second());
        }
        auto table = thermalDEM::SizeDistribution::table(pts);
        std::ostringstream log;
        log << "table, tableCoeffs { points (";
        for (const auto& p : pts) log << " (" << p.first << " " << p.second << ")";
        log << " ); }";
        r.add("sizeDistribution", log.str(), true);
        return table;
    }
    catch (const thermalDEM::InputError& e)
    {
        FatalIOErrorInFunction(kd)
            << e.where().c_str() << " " << e.keyword().c_str() << " " << e.value().c_str()
            << " is not valid; expected " << e.valid().c_str() << nl << exit(FatalIOError);
    }
    return thermalDEM::SizeDistribution::fixed(1);
}


particleKind readKind
(
    const word& name,
    const dictionary& kd,
    const dictionary& props,
    const thermalDEM::System& sys
)
{
    particleKind k;
    k.name = name;
    k.dict = &kd;
    keywordReader r(kd, propertiesKeywords::particles());
    k.materialName = r.get<word>("material");
    k.material = sys.materials().index(k.materialName);
    if (k.material < 0)
    {
        FatalIOErrorInFunction(kd)
            << "unknown material " << k.materialName << nl
            << "    Valid materials are: " << props.subDict("materials").sortedToc()
            << nl << exit(FatalIOError);
    }
    k.size = readSize(kd, r);
    k.seed = r.get<label>("seed");
    k.T = temperature(kd, r);
    k.log = r.str();
    return k;
}


} // namespace


// splitmix64 (Steele, Lea & Flood 2014, "Fast splittable pseudorandom number generators"):
// the i-th number of a seed's sequence without drawing the ones before it
double Foam::counterUniform(std::uint64_t seed, std::uint64_t i)
{
    std::uint64_t z = seed*0x9E3779B97F4A7C15ULL + (i + 1)*0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 30))*0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27))*0x94D049BB133111EBULL;
    z ^= z >> 31;
    return double(z >> 11)*0x1.0p-53;
}


Foam::scalar Foam::particleKind::diameter(label i) const
{
    if (size.isFixed()) return size.smallest();
    return size(counterUniform(std::uint64_t(seed), std::uint64_t(i)));
}


Foam::List<Foam::particleKind> Foam::readParticleKinds
(
    const dictionary& props,
    const thermalDEM::System& sys
)
{
    const dictionary& pd = props.subDict("particles");
    List<particleKind> kinds;
    if (pd.found("material"))
    {
        kinds.append(readKind("particles", pd, props, sys));
        return kinds;
    }
    for (const entry& e : pd)
    {
        if (e.isDict()) kinds.append(readKind(e.keyword(), e.dict(), props, sys));
    }
    if (kinds.empty())
    {
        FatalIOErrorInFunction(pd)
            << "particles holds no kind: expected material, d, T and fill or positionsFile,"
            << " or one sub-dictionary per kind, e.g." << nl
            << "    particles { small { material glass; d 1e-3; T 300; fill { ... } }"
            << " large { ... } }" << nl << exit(FatalIOError);
    }
    return kinds;
}


Foam::wordList Foam::kindNames(const List<particleKind>& kinds)
{
    wordList n(kinds.size());
    forAll(kinds, k) n[k] = kinds[k].name;
    return n;
}


Foam::scalar Foam::largestDiameter(const List<particleKind>& kinds)
{
    scalar d = 0;
    for (const particleKind& k : kinds) d = max(d, k.size.largest());
    return d;
}
