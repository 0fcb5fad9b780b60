// Release check: a contact that ends must not send its bodies apart faster than the
// restitution allows (e x approach speed, within a tolerance). A contact that does created
// energy, the sign of a time step too large for it; the run counts such contacts.
#pragma once

#include "thermalDEM/dem/particles.hpp"

#include <string>

namespace thermalDEM {

// What the run detected about itself.
struct Diagnostics
{
    long energyGainContacts = 0;    // contacts that ended faster than they began (beyond e)
    double worstReboundRatio = 0;   // largest (release speed)/(e * approach speed) seen
    std::string lastWarning;
};

class ReleaseCheck
{
public:
    // impactSpeed: the stability report's expected impact speed [m/s] (releases slower than
    // 1e-3 of it are not judged); tolerance: allowed excess of the rebound ratio [-].
    void configure(double impactSpeed, double tolerance)
    {
        floor_ = 1e-3 * impactSpeed;
        tolerance_ = tolerance;
    }

    // The contact of particle i with a partner (particle index, or -1 for the wall named
    // kind) has ended at separating speed vn; vn0 is its approach speed at first touch, reset
    // to 0 here.
    void release(double& vn0, double vn, double e, const char* kind, std::size_t i, long other,
                 const Particles& p);

    const Diagnostics& diagnostics() const { return diag_; }

private:
    double floor_ = 0, tolerance_ = 0;
    Diagnostics diag_;
};

} // namespace thermalDEM
