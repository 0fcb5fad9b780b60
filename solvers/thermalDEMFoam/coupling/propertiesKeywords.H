/*---------------------------------------------------------------------------*\
Namespace
    Foam::propertiesKeywords

Description
    The one list of valid keywords of each dictionary of
    constant/thermalDEMProperties, each with its meaning, unit and default
    (empty: required; "-": optional, no default). The readers take their
    defaults from here (keywordReader), and checkKeywords() stops on a keyword
    the list does not hold, naming the nearest valid one, so that a misspelt
    optional keyword is never silently ignored. Model coefficients
    (<Model>Coeffs) are described by the library's models themselves
    (common/coefficients.hpp) and checked by selectModel.
\*---------------------------------------------------------------------------*/
#ifndef propertiesKeywords_H
#define propertiesKeywords_H

#include "dictionary.H"
#include "IStringStream.H"
#include "OStringStream.H"

#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace Foam
{

struct keywordInfo
{
    word name;
    std::string unit;       // "[m]", "[-]", "yes|no", or the valid names
    std::string deflt;      // as written in the file; "": required, "-": optional
    std::string meaning;
};

struct keywordList
{
    word dictionary;        // as the error names it: "thermalDEMProperties", "materials.<name>"
    std::vector<keywordInfo> keys;

    //- The entry of key; a key not in the list is a programming error (FatalError)
    const keywordInfo& operator[](const word& key) const;
};

namespace propertiesKeywords
{
    const keywordList& topLevel();
    const keywordList& material();      // materials { <name> { ... } }
    const keywordList& particles();     // particles { ... }
    const keywordList& fill();          // particles { fill { ... } }
    const keywordList& wall();          // walls { <patch or regex> { ... } }
    const keywordList& injectionPositions();    // injection { <name> { type positions; } }
    const keywordList& injectionPatch();        // injection { <name> { type patch; } }
}

// Reads the keywords of one dictionary with the defaults of its keyword list
// (propertiesKeywords.C, the one place they are written), and keeps "key value" for the
// log, marking the values the file did not give.
class keywordReader
{
    const dictionary& dict_;
    const keywordList& keys_;
    std::ostringstream log_;

public:

    keywordReader(const dictionary& dict, const keywordList& keys) : dict_(dict), keys_(keys) {}

    //- The value given, else the listed default (a keyword without default is required)
    template<class T>
    T get(const word& key)
    {
        const keywordInfo& k = keys_[key];
        const bool given = dict_.found(key);
        T value{};
        if (given || k.deflt.empty() || k.deflt == "-")
        {
            value = dict_.get<T>(key);
        }
        else
        {
            IStringStream is(k.deflt);
            is >> value;
        }
        add(key, value, given);
        return value;
    }

    //- The listed default of key, as written in the file
    word deflt(const word& key) const
    {
        const std::string& d = keys_[key].deflt;
        return d == "-" ? word::null : word(d);
    }

    template<class T>
    void add(const word& key, const T& value, bool given)
    {
        if (log_.tellp() > 0) log_ << ", ";
        OStringStream v;
        if constexpr (std::is_same_v<T, bool>) v << (value ? "yes" : "no");
        else if constexpr (std::is_same_v<T, std::string>) v << value.c_str();   // unquoted
        else v << value;
        log_ << key << ' ' << v.str().c_str() << (given ? "" : " (default)");
    }

    std::string str() const { return log_.str(); }
};


//- Warn (IOWarning naming the file and line) when a temperature given is below
//  lowTemperature: more likely degrees Celsius typed for kelvin than a cryogenic bed, which
//  is valid, so the run goes on. what names the entry ("particles small", "wall inlet").
void warnIfNotKelvin(const dictionary& dict, const std::string& what, scalar T);

//- Below this a given temperature is warned about [K] (liquid nitrogen boils at 77 K, dry
//  ice sublimes at 195 K; water, the usual fluid here, freezes at 273 K)
constexpr scalar lowTemperature = 200;

//- Stop (FatalIOError) on the first keyword of dict that is not in valid nor in extra,
//  naming the nearest valid keyword (edit distance) and the valid ones
void checkKeywords
(
    const dictionary& dict,
    const keywordList& valid,
    const wordList& extra = wordList()
);

//- The nearest of candidates to key (Levenshtein distance, case-insensitive)
word nearestKeyword(const word& key, const wordList& candidates);

} // namespace Foam

#endif
