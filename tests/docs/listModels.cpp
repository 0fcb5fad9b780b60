// Prints every model family of the library that constant/thermalDEMProperties selects by
// name, with each model's coefficients (default and unit), and the defaults the solver's
// keyword list takes from the library, one record a line:
//   model <keyword> <Model>
//   coeff <keyword> <Model> <coefficient> <default|required> <unit>
//   default <keyword> <value>
// keywordReference.py compares them with docs/thermalDEMProperties.md.
#include "thermalDEM/common/error.hpp"
#include "thermalDEM/dem/conduction.hpp"
#include "thermalDEM/dem/integrator.hpp"
#include "thermalDEM/dem/settings.hpp"
#include "thermalDEM/dem/sizeDistribution.hpp"
#include "thermalDEM/exchange/cellVoidFraction.hpp"
#include "thermalDEM/exchange/convection.hpp"
#include "thermalDEM/exchange/drag.hpp"
#include "thermalDEM/exchange/particleVoidFraction.hpp"

#include <iostream>
#include <string>

namespace {

template<class Value>
void list(const std::string& keyword, const thermalDEM::Selector<Value>& models)
{
    for (const std::string& name : models.toc())
    {
        std::cout << "model " << keyword << ' ' << name << '\n';
        for (const auto& c : models.coefficients(name))
        {
            std::cout << "coeff " << keyword << ' ' << name << ' ' << c.name << ' '
                      << (c.required() ? std::string("required") : thermalDEM::str(c.defaultValue))
                      << ' ' << c.unit << '\n';
        }
    }
}

} // namespace

int main()
{
    using namespace thermalDEM;
    using namespace thermalDEM::exchange;
    list("dragModel", dragModels());
    list("convectionModel", convectionLaws());
    list("cellVoidFraction", cellMappings());
    list("particleVoidFraction", particleVoidFractions());
    list("conductionCorrection", conductionCorrections());
    list("temperatureIntegrator", temperatureIntegrators());
    list("sizeDistribution", sizeDistributions());
    std::cout << "default convectionModel " << defaultConvectionModel << '\n';
    std::cout << "default maxInitialOverlap " << str(DEMSettings().maxInitialOverlap) << '\n';
    return 0;
}
