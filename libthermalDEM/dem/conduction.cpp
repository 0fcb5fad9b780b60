#include "thermalDEM/dem/conduction.hpp"

#include <cmath>

namespace thermalDEM {

const Selector<ConductionCorrection>& conductionCorrections()
{
    static const Selector<ConductionCorrection> s(
        "conductionCorrection",
        {{"none", ConductionCorrection::none},
         {"ZhouYuZulli", ConductionCorrection::ZhouYuZulli},
         {"Morris", ConductionCorrection::Morris}});
    return s;
}

double harmonicConductivity(double li, double lj)
{
    return li + lj > 0 ? 2 * li * lj / (li + lj) : 0;
}

double conductanceCorrection(ConductionCorrection c, double EstarSim, double EstarReal)
{
    switch (c)
    {
        case ConductionCorrection::ZhouYuZulli: return std::pow(EstarSim / EstarReal, 0.2);
        case ConductionCorrection::Morris: return std::pow(EstarSim / EstarReal, 0.6);
        case ConductionCorrection::none: break;
    }
    return 1;
}

} // namespace thermalDEM
