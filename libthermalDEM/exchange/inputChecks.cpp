#include "thermalDEM/exchange/inputChecks.hpp"

#include "thermalDEM/common/error.hpp"

#include <cmath>

namespace thermalDEM {
namespace exchange {

void requirePositive(const std::string& where, const std::string& keyword, double value)
{
    if (!(value > 0.0) || !std::isfinite(value))
    {
        throw InputError(where, keyword, str(value), "a finite number > 0");
    }
}

void requireNonNegative(const std::string& where, const std::string& keyword, double value)
{
    if (!(value >= 0.0) || !std::isfinite(value))
    {
        throw InputError(where, keyword, str(value), "a finite number >= 0");
    }
}

void requireVoidFraction(const std::string& where, double eps)
{
    if (!(eps > 0.0 && eps <= 1.0))
    {
        throw InputError(where, "voidFraction", str(eps), "0 < voidFraction <= 1");
    }
}

} // namespace exchange
} // namespace thermalDEM
