#include "thermalDEM/dem/energyLedger.hpp"

namespace thermalDEM {

EnergyBudget bodyEnergies(const Particles& p, const Vec3& gravity, const EnergyLedger& ledger)
{
    EnergyBudget E;
    for (std::size_t i = 0; i < p.nOwned; ++i)
    {
        E.kinetic += 0.5 * p.mass[i] * norm2(p.v[i]);
        E.rotational += 0.5 / p.invInertia[i] * norm2(p.omega[i]);
        E.gravity -= p.mass[i] * dot(gravity, p.x[i]);
        E.heat += p.T[i] / p.invHeatCapacity[i];
    }
    E.dissipated = ledger.dissipated;
    E.frictionHeat = ledger.frictionHeat;
    E.impactHeat = ledger.impactHeat;
    E.wallHeat = ledger.wallHeat;
    E.conducted = ledger.conducted;
    return E;
}

} // namespace thermalDEM
