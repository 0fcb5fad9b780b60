// Test helper: a drag law selected by name through dragModels(), as the solver selects it.
#pragma once

#include "thermalDEM/exchange/drag.hpp"

#include <string>

namespace thermalDEM::test {

// The bound model of this name with these coefficients (defaults for those not given).
inline exchange::DragModel dragModel(const std::string& name,
                                     const CoefficientValues& given = {})
{
    const auto& models = exchange::dragModels();
    return models.select(name)(models.read(name, given));
}

} // namespace thermalDEM::test
