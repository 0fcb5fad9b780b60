// Checks of the inputs of the exchange laws; each throws thermalDEM::InputError naming the law
// ("where"), the keyword and the value, so the solver can report it against its dictionary.
// The laws run for every particle at every coupling step: the test is inline and builds no
// string; the message is composed only when a check fails.
#pragma once

#include <cmath>
#include <cstddef>

namespace thermalDEM {
namespace exchange {

// The failures (out of line; they compose the message and throw InputError).
[[noreturn]] void failPositive(const char* where, const char* keyword, double value);
[[noreturn]] void failNonNegative(const char* where, const char* keyword, double value);
[[noreturn]] void failVoidFraction(const char* where, double eps);
[[noreturn]] void failPositive(const char* where, const char* what, std::size_t index,
                               double value);

// value > 0 and finite
inline void requirePositive(const char* where, const char* keyword, double value)
{
    if (!(value > 0.0) || !std::isfinite(value)) failPositive(where, keyword, value);
}

// value > 0 and finite, for the index-th of many (keyword "<what> <index>", e.g. "radius of
// particle 17"; composed only on failure)
inline void requirePositive(const char* where, const char* what, std::size_t index,
                            double value)
{
    if (!(value > 0.0) || !std::isfinite(value)) failPositive(where, what, index, value);
}

// value >= 0 and finite
inline void requireNonNegative(const char* where, const char* keyword, double value)
{
    if (!(value >= 0.0) || !std::isfinite(value)) failNonNegative(where, keyword, value);
}

// 0 < eps <= 1 (keyword "voidFraction")
inline void requireVoidFraction(const char* where, double eps)
{
    if (!(eps > 0.0 && eps <= 1.0)) failVoidFraction(where, eps);
}

} // namespace exchange
} // namespace thermalDEM
