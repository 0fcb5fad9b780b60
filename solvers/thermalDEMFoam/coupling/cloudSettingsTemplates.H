// selectModel, included by cloudSettings.H
#include "thermalDEM/common/error.hpp"
#include "error.H"

#include <sstream>

template<class Value>
Foam::selectedModel<Value> Foam::selectModel
(
    const dictionary& dict,
    const word& key,
    const thermalDEM::Selector<Value>& models,
    const word& deflt,
    const word& logKey
)
{
    selectedModel<Value> m;
    const bool given = dict.found(key);
    m.name = deflt.empty() ? dict.get<word>(key) : dict.getOrDefault<word>(key, deflt);
    try
    {
        m.value = models.select(m.name);
    }
    catch (const thermalDEM::InputError&)
    {
        FatalIOErrorInFunction(dict)
            << "Unknown " << key << " " << m.name << nl
            << "    Valid " << key << "s are: " << models.names().c_str() << nl
            << exit(FatalIOError);
    }

    refuseOtherCoeffs(dict, key, m.name, models.toc());

    const word coeffsKey = m.name + "Coeffs";
    const auto& known = models.coefficients(m.name);
    std::string valid = "(";
    for (const auto& c : known) valid += (valid.size() > 1 ? " " : "") + c.name;
    valid += ")";
    thermalDEM::CoefficientValues givenCoeffs;
    const dictionary* cd = dict.findDict(coeffsKey);
    if (cd)
    {
        for (const entry& e : *cd)
        {
            bool isKnown = false;
            for (const auto& c : known) isKnown = isKnown || c.name == e.keyword();
            if (!isKnown)
            {
                FatalIOErrorInFunction(*cd)
                    << "Unknown coefficient " << e.keyword() << " in " << coeffsKey
                    << " of " << key << " " << m.name << nl
                    << "    Valid " << coeffsKey << " coefficients are: " << valid.c_str() << nl
                    << exit(FatalIOError);
            }
            givenCoeffs[e.keyword()] = cd->get<scalar>(e.keyword());
        }
    }
    for (const auto& c : known)
    {
        if (c.required() && !givenCoeffs.count(c.name))
        {
            FatalIOErrorInFunction(cd ? *cd : dict)
                << coeffsKey << " lacks " << c.name.c_str() << " [" << c.unit.c_str() << "], which "
                << key << " " << m.name << " requires" << nl
                << "    Valid " << coeffsKey << " coefficients are: " << valid.c_str() << nl
                << exit(FatalIOError);
        }
    }
    m.coeffs = models.read(m.name, givenCoeffs);

    std::ostringstream log;
    log << (logKey.empty() ? key : logKey) << ' ' << m.name << (given ? "" : " (default)");
    if (!known.empty())
    {
        log << ", " << coeffsKey << " {";
        for (const auto& c : known)
        {
            log << ' ' << c.name << ' ' << m.coeffs.at(c.name)
                << (givenCoeffs.count(c.name) ? "" : " (default)") << ';';
        }
        log << " }";
    }
    Info<< "thermalDEM: " << log.str().c_str() << nl;
    return m;
}
