// Materials of particles and walls, and the per-pair contact coefficients derived from them.
//
// A Material holds bulk properties (SI). Restitution and friction belong to a pair of materials;
// by default a pair takes the mean of the two materials' own e, mu and mu_roll, and setPair()
// overrides that. finalise() precomputes, for every pair, the effective moduli and the damping
// ratio calibrated so that the realised restitution of the (force-clipped) Hertz contact equals
// the input e (see hertz.hpp, calibratedDampingRatio).
#pragma once

#include <string>
#include <vector>

namespace thermalDEM {

struct Material
{
    std::string name;
    double E = 0;           // Young's modulus used by the contact law [Pa] (may be softened)
    double nu = 0;          // Poisson's ratio [-], -1 < nu < 0.5
    double rho = 0;         // density [kg/m3]
    double e = 1;           // coefficient of restitution with itself [-], 0 < e <= 1
    double mu = 0;          // sliding friction with itself [-], >= 0
    double muRoll = 0;      // rolling friction coefficient with itself [-], >= 0 (0 = none)
    double lambda = 0;      // thermal conductivity [W/(m K)]
    double cp = 0;          // specific heat capacity [J/(kg K)]
    double Ereal = 0;       // real Young's modulus for the conduction correction [Pa] (0 = E)
    double rollDamping = 0.3;   // EPSD rolling viscous damping ratio eta_r [-] (Ai et al. 2011)
};

// Contact coefficients of one ordered pair of materials (symmetric), or of a material and a wall.
struct PairCoefficients
{
    double e = 1, mu = 0, muRoll = 0, rollDamping = 0;
    double Estar = 0;       // 1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j                  [Pa]
    double Gstar = 0;       // 1/G* = 2(2-nu_i)(1+nu_i)/E_i + 2(2-nu_j)(1+nu_j)/E_j    [Pa]
    double EstarReal = 0;   // same as Estar with the real moduli                      [Pa]
    double dampRatio = 0;   // |beta| calibrated for the clipped Hertz contact           [-]
    double lambdaH = 0;     // harmonic mean conductivity 2 l_i l_j/(l_i + l_j)       [W/(m K)]
};

class MaterialTable
{
public:
    // Add a material; returns its index. Its values are checked here (InputError naming
    // the material and the value), the pairs in finalise().
    int add(const Material& m);

    // Restitution, friction and rolling friction for the pair (a, b), overriding the mean.
    void setPair(int a, int b, double e, double mu, double muRoll = 0);

    // Check every material and pair (throws InputError naming the material and the value)
    // and precompute the pair coefficients. Called by System::initialise().
    void finalise();

    int size() const { return int(materials_.size()); }
    const Material& operator[](int i) const { return materials_.at(i); }
    int index(const std::string& name) const;

    // Particle-particle pair (valid after finalise()).
    const PairCoefficients& pair(int a, int b) const { return pairs_[a * size() + b]; }

    // Particle of material a on a wall of material w; rigid: the wall does not deform (E_w -> inf).
    PairCoefficients wallPair(int a, int w, bool rigid) const;

private:
    struct Override { int a, b; double e, mu, muRoll; };
    std::vector<Material> materials_;
    std::vector<Override> overrides_;
    std::vector<PairCoefficients> pairs_;

    PairCoefficients combine(int a, int b, bool rigidB) const;
};

void validateMaterial(const Material& m);

} // namespace thermalDEM
