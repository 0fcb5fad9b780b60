// Selection of a model by name: the one mechanism of every model family of the library.
//
// One rule for every model family: class = file = key = dictionary keyword (BrownLawler, Gunn,
// ZhouYuZulli ...). A family is a map from name to value (a function pointer, a factory, an
// enum) and, per name, the description of the model's coefficients (coefficients.hpp); an
// unknown name throws InputError listing the valid names in sorted order, as OpenFOAM's
// run-time selection prints its sortedToc(), and so does an unknown coefficient name.
#pragma once

#include "thermalDEM/common/coefficients.hpp"
#include "thermalDEM/common/error.hpp"

#include <map>
#include <string>
#include <vector>

namespace thermalDEM {

template<class Value>
class Selector
{
public:
    struct Entry
    {
        Value value;
        std::vector<Coefficient> coefficients;
    };

    // A family whose models take no coefficients.
    Selector(std::string family, const std::map<std::string, Value>& table)
    :
        family_(std::move(family))
    {
        for (const auto& kv : table) table_[kv.first] = Entry{kv.second, {}};
    }

    // A family whose models have coefficients.
    static Selector withCoefficients(std::string family, std::map<std::string, Entry> table)
    {
        Selector s(std::move(family), {});
        s.table_ = std::move(table);
        return s;
    }

    const std::string& family() const { return family_; }

    const Value& select(const std::string& name) const { return entry(name).value; }

    // The coefficients of model name (empty if it has none).
    const std::vector<Coefficient>& coefficients(const std::string& name) const
    {
        return entry(name).coefficients;
    }

    // The complete coefficient values of model name from the given ones: an unknown
    // coefficient name or a missing required one throws InputError naming <name>Coeffs.
    CoefficientValues read(const std::string& name, const CoefficientValues& given) const
    {
        const auto& list = coefficients(name);
        std::string valid = "(";
        for (const auto& c : list) valid += (valid.size() > 1 ? " " : "") + c.name;
        valid += ")";
        CoefficientValues out;
        for (const auto& c : list) out[c.name] = c.defaultValue;
        for (const auto& kv : given)
        {
            if (!out.count(kv.first))
                throw InputError(name + "Coeffs", kv.first, str(kv.second),
                                 "a coefficient of " + name + ", one of " + valid);
            out[kv.first] = kv.second;
        }
        for (const auto& c : list)
            if (std::isnan(out[c.name]))
                throw InputError(name + "Coeffs", c.name, "(missing)",
                                 "a value [" + c.unit + "]: " + name + " requires it");
        return out;
    }

    // The valid names, sorted.
    std::vector<std::string> toc() const
    {
        std::vector<std::string> out;
        for (const auto& kv : table_) out.push_back(kv.first);
        return out;
    }

    // Sorted list of valid names, "(A B C)" as OpenFOAM prints a wordList.
    std::string names() const
    {
        std::string s = "(";
        for (const auto& kv : table_)
        {
            if (s.size() > 1) s += ' ';
            s += kv.first;
        }
        return s + ")";
    }

private:
    std::string family_;
    std::map<std::string, Entry> table_;

    const Entry& entry(const std::string& name) const
    {
        auto it = table_.find(name);
        if (it == table_.end())
        {
            throw InputError(family_, family_, name, "one of " + names());
        }
        return it->second;
    }
};

} // namespace thermalDEM
