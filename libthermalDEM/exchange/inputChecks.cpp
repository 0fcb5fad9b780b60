#include "thermalDEM/exchange/inputChecks.hpp"

#include "thermalDEM/common/error.hpp"

namespace thermalDEM {
namespace exchange {

void failPositive(const char* where, const char* keyword, double value)
{
    throw InputError(where, keyword, str(value), "a finite number > 0");
}

void failPositive(const char* where, const char* what, std::size_t index, double value)
{
    throw InputError(where, std::string(what) + " " + str(index), str(value),
                     "a finite number > 0");
}

void failNonNegative(const char* where, const char* keyword, double value)
{
    throw InputError(where, keyword, str(value), "a finite number >= 0");
}

void failVoidFraction(const char* where, double eps)
{
    throw InputError(where, "voidFraction", str(eps), "0 < voidFraction <= 1");
}

} // namespace exchange
} // namespace thermalDEM
