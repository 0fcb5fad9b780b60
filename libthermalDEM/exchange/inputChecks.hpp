// Checks of the inputs of the exchange laws; each throws thermalDEM::InputError naming the law
// ("where"), the keyword and the value, so the solver can report it against its dictionary.
#pragma once

#include <string>

namespace thermalDEM {
namespace exchange {

// value > 0 and finite
void requirePositive(const std::string& where, const std::string& keyword, double value);

// value >= 0 and finite
void requireNonNegative(const std::string& where, const std::string& keyword, double value);

// 0 < eps <= 1 (keyword "voidFraction")
void requireVoidFraction(const std::string& where, double eps);

} // namespace exchange
} // namespace thermalDEM
