// What one force pass over the contacts does, shared by the pair and the wall contacts.
//
// Two kinds of pass: the set-up pass of System::initialise() evaluates the forces of the
// initial state without advancing any contact history and records each particle's sum of
// conductances (for the stability report); a step pass advances the history by dt and counts
// the energies it dissipates or conducts.
#pragma once

#include <vector>

namespace thermalDEM {

enum class ForcePass { setUp, step };

struct ContactPass
{
    ForcePass kind = ForcePass::step;
    double dt = 0;                  // history increment [s]; 0 in the set-up pass
    bool rolling = false;           // EPSD rolling torque (some pair has muRoll > 0)
    bool conduction = true;
    bool impactHeating = false, frictionalHeating = false;
    std::vector<double>* sumH = nullptr;    // per-particle conductance sums (set-up pass only)

    bool advance() const { return kind == ForcePass::step; }
    bool heating() const { return impactHeating || frictionalHeating; }
};

} // namespace thermalDEM
