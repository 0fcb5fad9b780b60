// Energy accounting: the running sums of the energies the contacts dissipate, convert to heat
// or conduct, and the energies of the bodies now. System::energy() puts them together with
// the elastic energy stored in the contacts.
#pragma once

#include "thermalDEM/dem/particles.hpp"

namespace thermalDEM {

// Energies [J] for budgets and tests.
struct EnergyBudget
{
    double kinetic = 0, rotational = 0, gravity = 0, elastic = 0;
    double heat = 0;                // sum m c_p T over owned particles
    double dissipated = 0;          // work removed by damping and sliding (accumulated)
    double frictionHeat = 0;        // heat added by Phi_mu (accumulated)
    double impactHeat = 0;          // heat added by Phi_impact (accumulated)
    double wallHeat = 0;            // heat received from walls by conduction (accumulated)
    double conducted = 0;           // |heat| through particle-particle contacts (accumulated)
    double mechanical() const { return kinetic + rotational + gravity + elastic; }
};

// The accumulated sums, added to by the contact passes of every step [J].
struct EnergyLedger
{
    double dissipated = 0, frictionHeat = 0, impactHeat = 0, wallHeat = 0, conducted = 0;
};

// Kinetic, rotational, gravitational and thermal energy of the owned particles, with the
// ledger's sums; elastic left at 0 for the contacts to add.
EnergyBudget bodyEnergies(const Particles& p, const Vec3& gravity, const EnergyLedger& ledger);

} // namespace thermalDEM
