#include "thermalDEM/dem/contact.hpp"

namespace thermalDEM {

KernelCoefficients KernelCoefficients::from(const PairCoefficients& p)
{
    KernelCoefficients k;
    k.Estar = p.Estar;
    k.Gstar = p.Gstar;
    k.dampRatio = p.dampRatio;
    k.tanRatio = std::sqrt(4 * p.Gstar / p.Estar);     // sqrt(S_t/S_n) = sqrt(8 G*/(2 E*))
    k.mu = p.mu;
    k.muRoll = p.muRoll;
    k.rollDamping = p.rollDamping;
    return k;
}

double contactElasticEnergy(const KernelCoefficients& c, double Rstar, double delta,
                            const Vec3& shear)
{
    if (delta <= 0) return 0;
    return hertzElasticEnergy(c.Estar, Rstar, delta)
         + 0.5 * mindlinStiffness(c.Gstar, Rstar, delta) * norm2(shear);
}

} // namespace thermalDEM
