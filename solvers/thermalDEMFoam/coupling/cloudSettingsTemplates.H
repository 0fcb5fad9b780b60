// selectFrom, included by cloudSettings.H
#include "thermalDEM/common/error.hpp"
#include "error.H"

template<class Value>
Value Foam::selectFrom
(
    const dictionary& dict,
    const word& key,
    const thermalDEM::Selector<Value>& models,
    const word& deflt
)
{
    const word name = deflt.empty() ? dict.get<word>(key) : dict.getOrDefault<word>(key, deflt);
    try
    {
        return models.select(name);
    }
    catch (const thermalDEM::InputError&)
    {
        FatalIOErrorInFunction(dict)
            << "Unknown " << key << " " << name << nl
            << "    Valid " << key << "s are: " << models.names() << nl
            << exit(FatalIOError);
    }
    return models.select(name);   // not reached
}
