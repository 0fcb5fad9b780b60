#include "thermalDEM/dem/releaseCheck.hpp"

#include "thermalDEM/common/error.hpp"

namespace thermalDEM {

void ReleaseCheck::release(double& vn0, double vn, double e, const char* kind, std::size_t i,
                           long other, const Particles& p)
{
    // vn > 0: separating speed at release; vn0: approach speed at first touch.
    if (vn0 > 1e-299 && vn > floor_)
    {
        const double ratio = vn / (e * vn0);
        if (ratio > 1 + tolerance_)
        {
            ++diag_.energyGainContacts;
            if (ratio > diag_.worstReboundRatio)
            {
                diag_.worstReboundRatio = ratio;
                const std::string who = other >= 0
                    ? "particle " + str(p.gid[std::size_t(other)]) : "wall " + std::string(kind);
                diag_.lastWarning = "particle " + str(p.gid[i]) + " - " + who
                    + " contact released at " + str(vn) + " m/s after arriving at " + str(vn0)
                    + " m/s (e = " + str(e) + "): the contact created energy; the time step is "
                      "too large for it";
            }
        }
    }
    vn0 = 0;
}

} // namespace thermalDEM
