// Selection of a model by name.
//
// One rule for every model family: class = file = key = dictionary keyword (BrownLawler, Gunn,
// ZhouYuZulli ...). A family is a map from name to value (a function pointer, a factory, an
// enum); an unknown name throws InputError listing the valid names in sorted order, as
// OpenFOAM's run-time selection prints its sortedToc().
#pragma once

#include "common/error.hpp"

#include <map>
#include <string>

namespace thermalDEM {

template<class Value>
class Selector
{
public:
    Selector(std::string family, std::map<std::string, Value> table)
    :
        family_(std::move(family)), table_(std::move(table))
    {}

    const Value& select(const std::string& name) const
    {
        auto it = table_.find(name);
        if (it == table_.end())
        {
            throw InputError(family_, family_, name, "one of " + names());
        }
        return it->second;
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
    std::map<std::string, Value> table_;
};

} // namespace thermalDEM
