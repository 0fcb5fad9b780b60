#include "dem/stability.hpp"

#include <cmath>
#include <sstream>

namespace thermalDEM {

double rayleighTimeStep(double R, double rho, double E, double nu)
{
    const double pi = 3.14159265358979323846;
    const double G = E / (2 * (1 + nu));
    return pi * R * std::sqrt(rho / G) / (0.1631 * nu + 0.8766);
}

std::string StabilityReport::text() const
{
    std::ostringstream os;
    os.precision(4);
    os << "DEM stability report (dt = " << dt << " s)\n"
       << "  Rayleigh time step            " << rayleigh << " s\n"
       << "  Hertz contact time at " << impactSpeed << " m/s  " << contactDuration << " s\n"
       << "  mechanical limit on dt        " << dtMechanical << " s\n"
       << "  thermal, explicit m c/(H+hS)  " << thermalExplicit << " s\n"
       << "  thermal, conduction m c/H     " << thermalConduction << " s\n"
       << "  thermal limit on dt           " << dtThermal << " s\n"
       << "  drag relaxation m/beta        " << dragRelaxation << " s (exact update, no limit)\n"
       << "  binding limit: " << limiting << "\n";
    return os.str();
}

} // namespace thermalDEM
