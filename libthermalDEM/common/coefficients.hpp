// Coefficients of a model, described so that a caller can read them generically: each model
// has its own struct holding only its coefficients and a list of fields
// {name, pointer-to-member, unit}; the defaults are those of the struct. A caller (the solver)
// reads <Model>Coeffs from its dictionary by these names, logs the defaults it used, and
// Selector::read() rejects names the model does not have.
#pragma once

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace thermalDEM {

// One coefficient as a caller sees it. A required coefficient has no default (NaN).
struct Coefficient
{
    std::string name;
    double defaultValue;
    std::string unit;
    bool required() const { return std::isnan(defaultValue); }
};

// Values by name, complete after Selector::read() (given ones, defaults for the others).
using CoefficientValues = std::map<std::string, double>;

// A field of a coefficient struct C.
template<class C>
struct CoefficientField
{
    const char* name;
    double C::*member;
    const char* unit;
};

// The description of C's fields, defaults from a default-constructed C.
template<class C>
std::vector<Coefficient> describe(const std::vector<CoefficientField<C>>& fields)
{
    const C d{};
    std::vector<Coefficient> out;
    for (const auto& f : fields) out.push_back({f.name, d.*(f.member), f.unit});
    return out;
}

// A C with the values given (the defaults of C where a value is missing).
template<class C>
C assign(const std::vector<CoefficientField<C>>& fields, const CoefficientValues& v)
{
    C c{};
    for (const auto& f : fields)
    {
        auto it = v.find(f.name);
        if (it != v.end()) c.*(f.member) = it->second;
    }
    return c;
}

// Marks a coefficient without default (give it as a struct's initial value).
constexpr double requiredCoefficient = std::numeric_limits<double>::quiet_NaN();

} // namespace thermalDEM
